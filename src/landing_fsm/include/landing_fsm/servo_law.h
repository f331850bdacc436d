// The law that turns the vehicle's position relative to the pad into a velocity
// command while the pad is tracked. Two implementations, selectable with the
// `controller` parameter so evaluations can compare them: the paper's PID and a
// ViSP position-based visual servo.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "landing_fsm/params.h"

namespace landing_fsm {

class ServoLaw {
 public:
  virtual ~ServoLaw() = default;
  virtual void setParams(const Params& params) = 0;
  virtual void reset() = 0;
  // The horizontal proportional and derivative gains in force (Derived::kp_xy and
  // kd_xy, from the identified response). Only the PID takes them; the visual servo has
  // its own gain schedule (pbvs_gain_*) and ignores them.
  virtual void setHorizontalGains(double /*kp*/, double /*kd*/) {}
  // setpoint / measurement: vehicle position relative to the pad (x, y in ENU, z =
  // height above the pad), m. feedforward: pad velocity to follow, ENU m/s.
  // Returns the ENU velocity command, each axis within the law's output limits.
  virtual Eigen::Vector3d update(const Eigen::Vector3d& setpoint,
                                 const Eigen::Vector3d& measurement,
                                 const Eigen::Vector3d& feedforward, double dt) = 0;
};

std::unique_ptr<ServoLaw> makeServoLaw(const Params& params);

}  // namespace landing_fsm
