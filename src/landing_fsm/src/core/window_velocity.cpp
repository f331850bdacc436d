#include "landing_fsm/window_velocity.h"

#include <Eigen/Cholesky>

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

Eigen::Vector2d WindowVelocity::velocityNow() const {
  if (samples_.size() < 5 || samples_.back().first - samples_.front().first < window_s_ / 2) {
    return velocity();
  }
  // p(t) = c + v dt + a dt^2 / 2 with dt = t - newest (v is then the slope at the newest),
  // scaled by the window for conditioning: normal equations of [1 s s^2], s = dt / window.
  const double newest = samples_.back().first;
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Matrix<double, 3, 2> atp = Eigen::Matrix<double, 3, 2>::Zero();
  for (const auto& sample : samples_) {
    const double x = (sample.first - newest) / window_s_;
    const Eigen::Vector3d row(1.0, x, x * x);
    ata += row * row.transpose();
    atp += row * sample.second.transpose();
  }
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(ata);
  if (ldlt.info() != Eigen::Success) return velocity();
  const Eigen::Matrix<double, 3, 2> coefficients = ldlt.solve(atp);
  const Eigen::Vector2d v = coefficients.row(1).transpose() / window_s_;
  return v.allFinite() ? v : velocity();
}

}  // namespace landing_fsm
