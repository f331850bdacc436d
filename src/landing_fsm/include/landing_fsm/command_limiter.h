// The last stage of every command, whatever the state or law: speed saturation
// (horizontal norm, separate up / down limits) and a slew limit on the command
// vector (acceleration), so no setpoint the autopilot sees is ever out of bounds.
#pragma once

#include <Eigen/Core>

#include "landing_fsm/params.h"

namespace landing_fsm {

class CommandLimiter {
 public:
  void setParams(const Params& params) { params_ = params; }
  // Saturates `desired`, then moves the previous command towards it by at most
  // max_accel * dt. Non-finite input is replaced by zero velocity.
  Eigen::Vector3d limit(const Eigen::Vector3d& desired, double dt);
  // Saturation only (no memory), e.g. to check a command.
  Eigen::Vector3d saturate(const Eigen::Vector3d& desired) const;
  const Eigen::Vector3d& last() const { return last_; }

 private:
  Params params_;
  Eigen::Vector3d last_ = Eigen::Vector3d::Zero();
};

}  // namespace landing_fsm
