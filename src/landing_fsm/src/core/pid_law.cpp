#include "landing_fsm/pid_law.h"

#include <cmath>

namespace landing_fsm {

void PidLaw::setParams(const Params& params) {
  xy_ = params.pid_xy;
  axes_[0].setGains(xy_);
  axes_[1].setGains(xy_);
  axes_[2].setGains(params.pid_z);
}

void PidLaw::setHorizontalGains(double kp, double kd) {
  if (!std::isfinite(kp) || kp < 0.0 || !std::isfinite(kd) || kd < 0.0) return;
  if (kp == xy_.kp && kd == xy_.kd) return;
  xy_.kp = kp;
  xy_.kd = kd;
  axes_[0].setGains(xy_);
  axes_[1].setGains(xy_);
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
