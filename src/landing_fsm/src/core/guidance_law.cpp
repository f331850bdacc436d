#include "landing_fsm/guidance_law.h"

#include <algorithm>
#include <cmath>

namespace landing_fsm {

GuidanceLaw::GuidanceLaw(const Params& params) { setParams(params); }

void GuidanceLaw::setParams(const Params& params) {
  const bool new_law = !law_ || params.controller != params_.controller;
  params_ = params;
  if (new_law) {
    law_ = makeServoLaw(params_);
  } else {
    law_->setParams(params_);
  }
}

Eigen::Vector3d GuidanceLaw::approach(const Eigen::Vector2d& relative, double height,
                                      double search_height,
                                      const Eigen::Vector2d& pad_velocity) const {
  Eigen::Vector3d command = Eigen::Vector3d::Zero();
  const double distance = relative.norm();
  if (distance > 1e-6) {
    const double speed = params_.uwb_max_speed *
                         std::min(1.0, distance / std::max(params_.uwb_slowdown_radius, 1e-6));
    command.head<2>() = relative / distance * speed;
  }
  // The pad's own velocity is flown on top, so a moving pad is caught.
  command.head<2>() += params_.feedforward_gain * pad_velocity;
  if (std::isfinite(height)) command.z() = params_.uwb_kp_z * (search_height - height);
  return command;
}

Eigen::Vector3d GuidanceLaw::track(const Eigen::Vector2d& relative, double height,
                                   double setpoint_z, const Eigen::Vector2d& pad_velocity,
                                   const Eigen::Vector2d& pad_acceleration, double lead,
                                   double dt) {
  // The law drives e_p = p_i + p_0 to zero.
  const double z = std::isfinite(height) ? height : setpoint_z;
  const Eigen::Vector3d measurement(-relative.x(), -relative.y(), z);
  const Eigen::Vector3d setpoint(0.0, 0.0, setpoint_z);
  Eigen::Vector3d feedforward = Eigen::Vector3d::Zero();
  feedforward.head<2>() = params_.feedforward_gain * (pad_velocity + lead * pad_acceleration);
  return law_->update(setpoint, measurement, feedforward, dt);
}

}  // namespace landing_fsm
