#include "landing_fsm/pid_law.h"

namespace landing_fsm {

void PidLaw::setParams(const Params& params) {
  axes_[0].setGains(params.pid_xy);
  axes_[1].setGains(params.pid_xy);
  axes_[2].setGains(params.pid_z);
}

void PidLaw::reset() {
  for (Pid& axis : axes_) axis.reset();
}

Eigen::Vector3d PidLaw::update(const Eigen::Vector3d& setpoint, const Eigen::Vector3d& measurement,
                               const Eigen::Vector3d& feedforward, double dt) {
  Eigen::Vector3d u;
  for (int i = 0; i < 3; ++i)
    u[i] = axes_[i].update(setpoint[i], measurement[i], dt, feedforward[i]);
  return u;
}

}  // namespace landing_fsm
