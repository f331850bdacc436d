// The camera chain of the simulator: world -> base_link (true pose, tilt included)
// -> camera mount -> optical frame -> rendered image. A tag rendered from a tilted,
// yawed vehicle is detected by ViSP at the pose the chain predicts.
#include <gtest/gtest.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/detection/vpDetectorAprilTag.h>

#include <algorithm>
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

// A lens bends the image as camera_info says: each detected tag corner lies where the
// camera model's distortPoint puts the corner's pinhole projection, off the pinhole's by
// many pixels near the image's edge.
TEST(CameraSensor, TheLensBendsTheImageAsItsModelSays) {
  Scenario s = cameraScenario();
  s.camera.hfov_deg = 78.7;  // an equidistant lens of f ~390 px spans 94 deg on 640 px
  s.camera.distortion_model = "equidistant";
  s.camera.distortion = {-0.02, 0.004, -0.001, 0.0002};
  const FaultSchedule faults({}, s.uwb.anchors.size());
  CameraSensor camera(s, faults);
  const landing_geometry::PinholeCamera& lens = camera.model().pinhole();
  ASSERT_TRUE(lens.hasDistortion());
  // The pad off to the side of the view, where the lens bends most.
  const Eigen::Vector3d above = Eigen::Vector3d(1.0, -2.0, 0.0) + Eigen::Vector3d(-1.1, 0.9, 2.2);
  const CameraCapture c = captureAt(above, 0.0, 0.0, 0.3, s);
  ASSERT_TRUE(camera.capture(c));
  auto frames = camera.popDue(c.time);
  ASSERT_EQ(frames.size(), 1u);
  ASSERT_EQ(frames[0].image.getWidth(), 640u);

  vpDetectorAprilTag detector(vpDetectorAprilTag::TAG_36h11);
  ASSERT_TRUE(detector.detect(frames[0].image));
  ASSERT_EQ(detector.getNbObjects(), 1u);
  const std::vector<vpImagePoint> corners = detector.getPolygon(0);
  // The tag's corners in the pad frame, projected through the pinhole and then the lens.
  const vpHomogeneousMatrix cMt = camera.cameraFromPad(c) * camera.renderer().tagToPad(0);
  double worst = 0.0, bend = 0.0;
  for (const vpImagePoint& corner : corners) {
    double best = HUGE_VAL, pinhole_offset = 0.0;
    for (double sx : {-1.0, 1.0}) {
      for (double sy : {-1.0, 1.0}) {
        vpColVector p(4);
        p[0] = sx * s.tag.size / 2.0;
        p[1] = sy * s.tag.size / 2.0;
        p[2] = 0.0;
        p[3] = 1.0;
        const vpColVector q = cMt * p;
        const Eigen::Vector2d ideal = lens.project({q[0], q[1], q[2]});
        const Eigen::Vector2d raw = lens.distortPoint(ideal);
        const double d = std::hypot(raw.x() - corner.get_u(), raw.y() - corner.get_v());
        if (d < best) {
          best = d;
          pinhole_offset = (raw - ideal).norm();
        }
      }
    }
    worst = std::max(worst, best);
    bend = std::max(bend, pinhole_offset);
  }
  EXPECT_LT(worst, 1.0);  // px: the detector's corner accuracy on a rendered tag
  EXPECT_GT(bend, 10.0);  // px: the lens moved the corners far more than that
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
