#include "landing_fsm/window_velocity.h"

namespace landing_fsm {

void WindowVelocity::add(double stamp, const Eigen::Vector2d& position) {
  if (!position.allFinite()) return;
  if (!samples_.empty() && stamp <= samples_.back().first) return;
  samples_.emplace_back(stamp, position);
  while (samples_.front().first < stamp - window_s_) samples_.pop_front();
}

Eigen::Vector2d WindowVelocity::velocity() const {
  if (samples_.size() < 3 || samples_.back().first - samples_.front().first < window_s_ / 2) {
    return Eigen::Vector2d::Zero();
  }
  // Centred on the mean time for numerical conditioning.
  double mean_t = 0.0;
  Eigen::Vector2d mean_p = Eigen::Vector2d::Zero();
  for (const auto& s : samples_) {
    mean_t += s.first;
    mean_p += s.second;
  }
  mean_t /= samples_.size();
  mean_p /= samples_.size();
  double stt = 0.0;
  Eigen::Vector2d stp = Eigen::Vector2d::Zero();
  for (const auto& s : samples_) {
    const double dt = s.first - mean_t;
    stt += dt * dt;
    stp += dt * (s.second - mean_p);
  }
  return stt > 0.0 ? Eigen::Vector2d(stp / stt) : Eigen::Vector2d::Zero();
}

}  // namespace landing_fsm
