// The camera chain of the simulator: world -> base_link (true pose, tilt included)
// -> camera mount -> optical frame -> rendered image. A tag rendered from a tilted,
// yawed vehicle is detected by ViSP at the pose the chain predicts.
#include <gtest/gtest.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/detection/vpDetectorAprilTag.h>

#include <cmath>

#include "landing_sim/camera_sensor.h"

namespace landing_sim {
namespace {

Scenario cameraScenario() {
  Scenario s;
  s.platform.motion = PlatformMotionKind::kStatic;
  s.platform.start = Eigen::Vector2d(1.0, -2.0);
  s.platform.heading_deg = 20.0;
  s.camera.latency_s = 0.0;
  s.camera.noise_std = 0.0;
  return s;
}

CameraCapture captureAt(const Eigen::Vector3d& position, double roll, double pitch, double yaw,
                        const Scenario& s) {
  CameraCapture c;
  c.time = 0.125;
  c.world_from_base.translate(position);
  c.world_from_base.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  c.pad = PlatformMotion(s.platform).at(0.0);
  return c;
}

TEST(CameraSensor, OpticalFrameFollowsTheIntegrationConvention) {
  Scenario s = cameraScenario();
  s.platform.start = Eigen::Vector2d(0.0, 0.0);
  s.platform.heading_deg = 0.0;
  const FaultSchedule faults({}, s.uwb.anchors.size());
  const CameraSensor camera(s, faults);
  // Level, heading east, 0.5 m east of the pad at 2.5 m: the pad is behind the
  // vehicle, i.e. image down (optical +y), 2.5 m along the optical axis.
  const vpHomogeneousMatrix cMp =
      camera.cameraFromPad(captureAt(Eigen::Vector3d(0.5, 0.0, 2.5), 0, 0, 0, s));
  EXPECT_NEAR(cMp[0][3], 0.0, 1e-12);
  EXPECT_NEAR(cMp[1][3], 0.5, 1e-12);
  EXPECT_NEAR(cMp[2][3], 2.5, 1e-12);
  // Pad z (up) points back at the camera: optical -z.
  EXPECT_NEAR(cMp[2][2], -1.0, 1e-12);
}

TEST(CameraSensor, TiltedViewIsDetectedAtThePredictedPose) {
  const Scenario s = cameraScenario();
  const FaultSchedule faults({}, s.uwb.anchors.size());
  CameraSensor camera(s, faults);
  const Eigen::Vector3d above = Eigen::Vector3d(1.0, -2.0, 0.0) + Eigen::Vector3d(0.3, 0.2, 2.0);
  const CameraCapture c = captureAt(above, 0.14, -0.09, 0.5, s);
  ASSERT_TRUE(camera.capture(c));
  auto frames = camera.popDue(c.time);
  ASSERT_EQ(frames.size(), 1u);

  vpDetectorAprilTag detector(vpDetectorAprilTag::TAG_36h11);
  detector.setZAlignedWithCameraAxis(true);
  std::vector<vpHomogeneousMatrix> poses;
  detector.detect(frames[0].image, s.tag.size, camera.model().intrinsics(), poses);
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_EQ(detector.getTagsId()[0], s.tag.id);

  const vpHomogeneousMatrix expected = camera.cameraFromPad(c) * camera.renderer().tagToPad(0);
  const vpHomogeneousMatrix diff = expected.inverse() * poses[0];
  EXPECT_LT(diff.getTranslationVector().frobeniusNorm(), 0.02);  // 2 cm at 2 m
  EXPECT_LT(vpThetaUVector(diff.getRotationMatrix()).getTheta() * 180.0 / M_PI, 2.0);
}

TEST(CameraSensor, BoardFromTheScenario) {
  Scenario s = cameraScenario();
  s.board.tags.push_back(landing_geometry::BoardTag{5, 0.1, 0.35, -0.35});
  const FaultSchedule faults({}, s.uwb.anchors.size());
  const CameraSensor camera(s, faults);
  ASSERT_EQ(camera.renderer().board().tags.size(), 2u);
  EXPECT_EQ(camera.renderer().board().tags[0].id, s.tag.id);
  EXPECT_EQ(camera.renderer().board().tags[1].id, 5);
  EXPECT_DOUBLE_EQ(camera.renderer().board().pad_size, s.platform.size);

  s.board.pad_size = 0.4;  // the 0.38 m tag with its white border is 0.475 m wide
  try {
    CameraSensor too_small(s, faults);
    ADD_FAILURE() << "a board larger than the pad was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("scenario: tag / board / platform.size: "),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace landing_sim
