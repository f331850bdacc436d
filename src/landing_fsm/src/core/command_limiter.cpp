#include "landing_fsm/command_limiter.h"

#include <algorithm>
#include <cmath>

namespace landing_fsm {

Eigen::Vector3d CommandLimiter::saturate(const Eigen::Vector3d& desired) const {
  if (!desired.allFinite()) return Eigen::Vector3d::Zero();
  Eigen::Vector3d out = desired;
  const double horizontal = out.head<2>().norm();
  if (horizontal > params_.max_horizontal_speed) {
    out.head<2>() *= params_.max_horizontal_speed / horizontal;
  }
  out.z() = std::clamp(out.z(), -params_.max_down_speed, params_.max_up_speed);
  return out;
}

Eigen::Vector3d CommandLimiter::limit(const Eigen::Vector3d& desired, double dt) {
  const Eigen::Vector3d target = saturate(desired);
  // Limits lowered live (dynamic_reconfigure) act at once: the previous command is
  // brought inside them first, the only step that may exceed the slew limit (and
  // only ever towards zero).
  last_ = saturate(last_);
  // Both ends lie in the (convex) saturation set, so every point between does too.
  const Eigen::Vector3d step = target - last_;
  const double max_step = params_.max_accel * std::max(dt, 0.0);
  const double norm = step.norm();
  last_ = norm > max_step ? Eigen::Vector3d(last_ + step * (max_step / norm)) : target;
  return last_;
}

}  // namespace landing_fsm
