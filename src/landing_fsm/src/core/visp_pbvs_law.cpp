#include "landing_fsm/visp_pbvs_law.h"

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpMatrix.h>
#include <visp3/core/vpVelocityTwistMatrix.h>
#include <visp3/vs/vpAdaptiveGain.h>

#include <algorithm>
#include <cmath>

namespace landing_fsm {

VispPbvsLaw::VispPbvsLaw(const Params& params) {
  task_.setServo(vpServo::EYEINHAND_L_cVe_eJe);
  task_.setInteractionMatrixType(vpServo::CURRENT);
  // The "camera" of the law is the gravity-aligned vehicle frame itself and the
  // command is that frame's velocity, so both twists are identities.
  task_.set_cVe(vpVelocityTwistMatrix());
  vpMatrix eJe(6, 6);
  eJe.eye();
  task_.set_eJe(eJe);
  task_.addFeature(translation_);
  task_.addFeature(rotation_);
  setParams(params);
}

void VispPbvsLaw::setParams(const Params& params) {
  task_.setLambda(
      vpAdaptiveGain(params.pbvs_gain_zero, params.pbvs_gain_inf, params.pbvs_gain_slope));
  output_limit_ = Eigen::Vector3d(params.pid_xy.output_limit, params.pid_xy.output_limit,
                                  params.pid_z.output_limit);
}

Eigen::Vector3d VispPbvsLaw::update(const Eigen::Vector3d& setpoint,
                                    const Eigen::Vector3d& measurement,
                                    const Eigen::Vector3d& feedforward, double /*dt*/) {
  // cdMc: the vehicle (current frame) expressed in the desired frame.
  const Eigen::Vector3d t = measurement - setpoint;
  if (!t.allFinite() || !feedforward.allFinite()) return Eigen::Vector3d::Zero();
  const vpHomogeneousMatrix cdMc(t.x(), t.y(), t.z(), 0.0, 0.0, 0.0);
  translation_.buildFrom(cdMc);
  rotation_.buildFrom(cdMc);
  const vpColVector v = task_.computeControlLaw();
  Eigen::Vector3d u;
  for (int i = 0; i < 3; ++i) {
    u[i] = std::clamp(v[i] + feedforward[i], -output_limit_[i], output_limit_[i]);
  }
  return u;
}

}  // namespace landing_fsm
