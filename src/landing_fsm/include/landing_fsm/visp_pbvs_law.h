// Position-based visual servoing with ViSP's vpServo: the current frame is the
// vehicle, the desired frame the hover point above the pad, the features are the
// translation cdTc (vpFeatureTranslation::cdMc) and the rotation cdThetaUc. With
// eye-in-hand, L_cVe_eJe and identity cVe / eJe the law is v = -lambda L^+ (s - s*),
// lambda a vpAdaptiveGain (high near the goal, bounded far away). Yaw is not
// controlled (cdRc = I), so only the translational velocity is used.
#pragma once

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/visual_features/vpFeatureThetaU.h>
#include <visp3/visual_features/vpFeatureTranslation.h>
#include <visp3/vs/vpServo.h>

#include "landing_fsm/servo_law.h"

namespace landing_fsm {

class VispPbvsLaw : public ServoLaw {
 public:
  explicit VispPbvsLaw(const Params& params);
  void setParams(const Params& params) override;
  void reset() override {}
  Eigen::Vector3d update(const Eigen::Vector3d& setpoint, const Eigen::Vector3d& measurement,
                         const Eigen::Vector3d& feedforward, double dt) override;

 private:
  vpServo task_;
  vpFeatureTranslation translation_{vpFeatureTranslation::cdMc};
  vpFeatureThetaU rotation_{vpFeatureThetaU::cdRc};
  Eigen::Vector3d output_limit_ = Eigen::Vector3d::Zero();
};

}  // namespace landing_fsm
