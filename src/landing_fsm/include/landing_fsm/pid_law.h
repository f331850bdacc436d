// The paper's position PID (eq. 20-22), one Pid per ENU axis.
#pragma once

#include <array>

#include "landing_fsm/pid.h"
#include "landing_fsm/servo_law.h"

namespace landing_fsm {

class PidLaw : public ServoLaw {
 public:
  explicit PidLaw(const Params& params) { setParams(params); }
  void setParams(const Params& params) override;
  void reset() override;
  void setHorizontalGains(double kp, double kd) override;
  Eigen::Vector3d update(const Eigen::Vector3d& setpoint, const Eigen::Vector3d& measurement,
                         const Eigen::Vector3d& feedforward, double dt) override;

 private:
  std::array<Pid, 3> axes_;
  PidGains xy_;  // pid_xy with the proportional and derivative gains in force
};

}  // namespace landing_fsm
