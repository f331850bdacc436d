// Detection, pose, flip resolution, the landing board and ROI tracking on images
// rendered by landing_sim's PadRenderer (the simulator's own camera).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rendered_scene.h"
#include "tag_servo/board_visibility.h"
#include "tag_servo/frames.h"
#include "tag_servo/pad_detector.h"

namespace tag_servo {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct Frame {
  vpImage<unsigned char> image;
  vpHomogeneousMatrix pMc;  // ground truth
  Eigen::Vector3d up;
};

Frame renderFrame(const RenderedScene& scene, const vpHomogeneousMatrix& pMb, unsigned seed,
                  double noise = 2.0) {
  Frame f;
  f.pMc = scene.cameraInPad(pMb);
  std::mt19937 rng(seed);
  scene.render(f.pMc, noise, rng, f.image);
  f.up = RenderedScene::upInCamera(f.pMc);
  return f;
}

// Body pose at `height` with the given attitude, placed so that the optical axis
// passes 5 % of the height beside the pad centre (keeps tilted views on the pad).
vpHomogeneousMatrix lookingAtPad(const RenderedScene& scene, double height, double roll,
                                 double pitch, double yaw) {
  const vpHomogeneousMatrix pMb = RenderedScene::bodyInPad(0, 0, height, roll, pitch, yaw);
  const Eigen::Isometry3d pTc = toEigen(scene.cameraInPad(pMb));
  const Eigen::Vector3d axis = pTc.linear().col(2);
  const Eigen::Vector3d hit = pTc.translation() + axis * (-pTc.translation().z() / axis.z());
  return RenderedScene::bodyInPad(-hit.x() + 0.05 * height, -hit.y(), height, roll, pitch, yaw);
}

// Horizontal error (m) of the pad centre, in the level frame, and the angle between
// the estimated and true pad normal.
struct Error {
  double horizontal;
  double normal_deg;
};

Error padError(const Frame& f, const PadMeasurement& m) {
  const Eigen::Isometry3d truth = toEigen(f.pMc).inverse();  // cMp
  const Eigen::Isometry3d est = toEigen(m.cMp);
  const Eigen::Vector3d d = toEigen(f.pMc).linear() * (est.translation() - truth.translation());
  const double cosang = truth.linear().col(2).dot(est.linear().col(2));
  return {d.head<2>().norm(), std::acos(std::min(1.0, cosang)) / kDeg};
}

TEST(RenderedDetection, PoseAcrossHeightsAndTilts) {
  // The paper's single 0.38 m tag, full-resolution detection.
  RenderedScene scene{landing_sim::paperBoard()};
  PadDetectorConfig config;
  config.detector.decimate = 1.0;
  config.use_roi = false;
  PadDetector pad_detector(scene.board(), config);
  unsigned seed = 1;
  for (double h : {0.5, 1.0, 2.0, 4.0, 8.0}) {
    for (double tilt_deg : {0.0, 10.0, 25.0}) {
      // Tilt by rolling and pitching the vehicle; shift it so the pad stays in view.
      const double t = tilt_deg * kDeg;
      const vpHomogeneousMatrix pMb = lookingAtPad(scene, h, 0.5 * t, t, 0.3);
      const Frame f = renderFrame(scene, pMb, seed++);
      const PadDetectorResult r = pad_detector.process(0.0, f.image, scene.camera(), &f.up);
      ASSERT_TRUE(r.pad_found) << "h=" << h << " tilt=" << tilt_deg << ": " << r.why;
      const Error e = padError(f, r.pad);
      // Single noisy frames: within 1.5 % of the height (the bench reports medians);
      // at 8 m the tag spans 14 px and its scale, hence depth, is good to ~2 %.
      EXPECT_LT(e.horizontal, 0.015 * h + 0.002) << "h=" << h << " tilt=" << tilt_deg;
      EXPECT_LT(e.normal_deg, 10.0) << "h=" << h << " tilt=" << tilt_deg;
      EXPECT_NEAR(r.pad.cMp[2][3], toEigen(f.pMc).inverse().translation().z(), 0.03 * h);
      EXPECT_GT(r.pad.covariance_cam(0, 0), 0.0);
    }
  }
}

TEST(RenderedDetection, CovarianceGrowsWithDistance) {
  RenderedScene scene{landing_sim::paperBoard()};
  PadDetectorConfig config;
  config.use_roi = false;
  config.detector.decimate = 1.0;
  PadDetector pad_detector(scene.board(), config);
  double last = 0.0;
  for (double h : {1.0, 2.0, 4.0}) {
    const Frame f = renderFrame(scene, RenderedScene::bodyInPad(0, 0, h), 3);
    const PadDetectorResult r = pad_detector.process(0.0, f.image, scene.camera(), &f.up);
    ASSERT_TRUE(r.pad_found);
    EXPECT_GT(r.pad.covariance_cam(2, 2), 3.0 * last);  // depth sigma ~ h^2
    last = r.pad.covariance_cam(2, 2);
  }
}

TEST(RenderedDetection, GravityResolvesTheFlip) {
  // A small, distant tag off the optical axis: both planar solutions fit the corners
  // to a fraction of a pixel, their normals ~40 deg apart. The attitude must pick the
  // level one every time.
  RenderedScene scene{landing_sim::paperBoard()};
  PadDetectorConfig config;
  config.use_roi = false;
  config.detector.decimate = 1.0;
  PadDetector pad_detector(scene.board(), config);
  int ambiguous = 0;
  for (unsigned seed = 0; seed < 12; ++seed) {
    const double h = 6.0 + (seed % 3);
    const double off = (0.3 + 0.1 * (seed % 4)) * h;
    const Frame f = renderFrame(
        scene, RenderedScene::bodyInPad(off, 0.2 * (seed % 2), h, 0.02, -0.02, 0.1 * seed), seed);
    const PadDetectorResult r = pad_detector.process(0.0, f.image, scene.camera(), &f.up);
    ASSERT_TRUE(r.pad_found) << r.why;
    EXPECT_LT(padError(f, r.pad).normal_deg, 10.0) << "seed " << seed;
    EXPECT_LT(padError(f, r.pad).horizontal, 0.015 * h) << "seed " << seed;
    ASSERT_EQ(r.observations.size(), 1u);
    const auto& cands = r.observations[0].candidates;
    ASSERT_EQ(cands.size(), 2u) << "seed " << seed;
    if (cands[1].residual_px < 3.0 * cands[0].residual_px + 0.5) ++ambiguous;
    // The rejected solution is the mirror: far from level.
    EXPECT_GT(std::max(padTilt(cands[0].cMt, f.up), padTilt(cands[1].cMt, f.up)), 20 * kDeg);
  }
  EXPECT_GE(ambiguous, 8);  // the residual alone could not have told them apart
}

TEST(RenderedDetection, RejectsAPoseWhenThePadIsNotLevel) {
  // The attitude says the camera looks straight down but the image shows the pad at
  // 50 deg: no solution is level, so no pose (rather than a wrong one).
  RenderedScene scene{landing_sim::paperBoard()};
  PadDetectorConfig config;
  config.use_roi = false;
  PadDetector pad_detector(scene.board(), config);
  const Frame f = renderFrame(scene, lookingAtPad(scene, 1.5, 0, 50 * kDeg, 0), 5);
  const Eigen::Vector3d wrong_up(0, 0, -1);
  const PadDetectorResult r = pad_detector.process(0.0, f.image, scene.camera(), &wrong_up);
  EXPECT_EQ(r.observations.size(), 1u);
  EXPECT_FALSE(r.pad_found);
}

TEST(RenderedDetection, BoardStaysMeasurableFromFarToTouchdown) {
  RenderedScene scene{landingBoard()};
  PadDetectorConfig config;
  config.detector.decimate = 1.0;
  config.use_roi = false;
  PadDetector pad_detector(scene.board(), config);
  for (double h : {6.0, 2.0, 0.6, 0.2}) {
    const Frame f = renderFrame(scene, RenderedScene::bodyInPad(0.01, 0.02, h, 0.02, -0.03), 7);
    const PadDetectorResult r = pad_detector.process(0.0, f.image, scene.camera(), &f.up);
    ASSERT_TRUE(r.pad_found) << "h=" << h << ": " << r.why;
    EXPECT_LT(padError(f, r.pad).horizontal, 0.005 * h + 0.002) << "h=" << h;
    std::vector<int> ids;
    for (const auto& t : r.pad.tags) ids.push_back(t.id);
    if (h == 0.2) {
      // Only the small centre tag fits: the pad centre comes from its offset.
      EXPECT_EQ(ids, std::vector<int>{1});
    }
    if (h == 2.0) {
      EXPECT_GE(ids.size(), 2u);  // several tags fused into one pose
    }
  }
}

TEST(RenderedDetection, UnconfiguredTagGivesNoPose) {
  landing_sim::Board board = landing_sim::paperBoard();
  board.tags[0].id = 5;
  RenderedScene scene{board};
  PadBoard configured = scene.board();
  configured.tags[0].id = 0;  // we look for id 0, the pad shows id 5
  PadDetector pad_detector(configured, PadDetectorConfig());
  const Frame f = renderFrame(scene, RenderedScene::bodyInPad(0, 0, 2.0), 9);
  const PadDetectorResult r = pad_detector.process(0.0, f.image, scene.camera(), &f.up);
  ASSERT_EQ(r.observations.size(), 1u);
  EXPECT_EQ(r.observations[0].id, 5);
  EXPECT_TRUE(r.observations[0].candidates.empty());
  EXPECT_FALSE(r.pad_found);
}

// fuzz_detector's crash (crash-439022131f...): a tag in view with a camera whose focal
// length is positive but far below a pixel made vpCameraParameters throw out of
// TagDetector::detect. Such a camera is invalid: the tag is reported without a pose.
TEST(RenderedDetection, DenormalFocalLengthGivesNoPoseAndNoThrow) {
  RenderedScene scene{landing_sim::paperBoard()};
  PadDetector pad_detector(scene.board(), PadDetectorConfig());
  const Frame f = renderFrame(scene, RenderedScene::bodyInPad(0, 0, 2.0), 9);
  CameraModel cam = scene.camera();
  cam.fx = 1e-300;
  PadDetectorResult r;
  EXPECT_NO_THROW(r = pad_detector.process(0.0, f.image, cam, &f.up));
  ASSERT_EQ(r.observations.size(), 1u);
  EXPECT_FALSE(r.pad_found);
}

// A rendered pinhole image warped through `cam`'s distortion: raw pixel (u, v) shows the
// ideal pixel undistortPoint(u, v) (nearest neighbour; white outside the rendered view).
vpImage<unsigned char> distortImage(const vpImage<unsigned char>& pinhole, const CameraModel& cam) {
  std::vector<Eigen::Vector2d> grid;
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) grid.emplace_back(u, v);
  }
  const std::vector<Eigen::Vector2d> ideal = cam.undistort(grid);
  vpImage<unsigned char> distorted(cam.height, cam.width, 255);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const int u = static_cast<int>(std::lround(ideal[i].x())),
              v = static_cast<int>(std::lround(ideal[i].y()));
    if (u >= 0 && v >= 0 && u < cam.width && v < cam.height) {
      distorted[static_cast<int>(grid[i].y())][static_cast<int>(grid[i].x())] = pinhole[v][u];
    }
  }
  return distorted;
}

// Detect in the distorted image with the distortion in the camera model, and without: the
// pose must match the truth with it and be worse without.
void expectUndistortedPose(const CameraModel& cam, double tolerance_m) {
  RenderedScene scene{landing_sim::paperBoard()};
  const Frame f = renderFrame(scene, RenderedScene::bodyInPad(0.6, 0.4, 2.0, 0.05, 0.05), 11);
  const vpImage<unsigned char> distorted = distortImage(f.image, cam);
  PadDetectorConfig config;
  config.use_roi = false;
  PadDetector with(scene.board(), config), without(scene.board(), config);
  const PadDetectorResult r = with.process(0.0, distorted, cam, &f.up);
  ASSERT_TRUE(r.pad_found) << r.why;
  const PadDetectorResult r0 = without.process(0.0, distorted, scene.camera(), &f.up);
  ASSERT_TRUE(r0.pad_found) << r0.why;
  const double e = padError(f, r.pad).horizontal, e0 = padError(f, r0.pad).horizontal;
  EXPECT_LT(e, tolerance_m);  // nearest-neighbour warping costs some accuracy
  EXPECT_LT(e * 3.0, e0) << "undistorted " << e << " m, ignoring distortion " << e0 << " m";
}

TEST(RenderedDetection, DistortedImageCornersAreUndistorted) {
  RenderedScene scene{landing_sim::paperBoard()};
  CameraModel cam = scene.camera();
  cam.distortion = {-0.25, 0.07, 0.0, 0.0, 0.0};
  expectUndistortedPose(cam, 0.02);
}

// The fisheye model of camera_info ("equidistant"), a wide lens' usual calibration.
TEST(RenderedDetection, FisheyeImageCornersAreUndistorted) {
  RenderedScene scene{landing_sim::paperBoard()};
  CameraModel cam = scene.camera();
  cam.model = landing_geometry::DistortionModel::kEquidistant;
  cam.distortion = {-0.03, 0.01, -0.002, 0.0005};
  expectUndistortedPose(cam, 0.02);
}

TEST(RenderedDetection, RoiTrackingFollowsAMovingPadAndFallsBack) {
  RenderedScene scene{landing_sim::paperBoard()};
  PadDetectorConfig config;
  PadDetector roi(scene.board(), config);
  config.use_roi = false;
  PadDetector full(scene.board(), config);
  int hits = 0;
  for (int k = 0; k < 12; ++k) {
    const double t = k * 0.125;
    // The pad drifts at 0.3 m/s under a vehicle at 3 m.
    const Frame f = renderFrame(scene, RenderedScene::bodyInPad(-0.3 * t, 0.1, 3.0), 20 + k);
    const PadDetectorResult a = roi.process(t, f.image, scene.camera(), &f.up);
    const PadDetectorResult b = full.process(t, f.image, scene.camera(), &f.up);
    ASSERT_TRUE(a.pad_found && b.pad_found);
    if (a.roi_hit) {
      ++hits;
      EXPECT_LT(a.roi.width * a.roi.height, 640 * 480 / 4);
    }
    // Both within the accuracy target (the ROI's crop moves the decimation grid).
    EXPECT_LT(padError(f, a.pad).horizontal, 0.015);
    EXPECT_LT(padError(f, b.pad).horizontal, 0.015);
  }
  EXPECT_GE(hits, 10);  // all but the first frame (and maybe the second)
  // A jump out of the predicted region: the full-frame fallback still finds it.
  const Frame far = renderFrame(scene, RenderedScene::bodyInPad(1.5, -1.0, 3.0), 40);
  const PadDetectorResult c = roi.process(1.5, far.image, scene.camera(), &far.up);
  EXPECT_TRUE(c.pad_found);
  EXPECT_FALSE(c.roi_hit);
}

// BoardVisibility's heights bound where the detector really finds the tag: found at
// the decode limit (min_tag_px 16 px; the detector reaches 10-12 px on these images)
// and at the fit height in the worst yaw (45 deg), lost at twice the decode limit and
// at 45 % of the fit height (the printed outline cannot fit there in any yaw).
TEST(RenderedDetection, BoardVisibilityHeightsBoundWhereTheTagIsFound) {
  for (const char* family : {"tag36h11", "tag25h9", "tag16h5"}) {
    for (double hfov : {60.0, 120.0}) {
      landing_sim::Board b;
      b.family = family;
      b.tags = {landing_sim::BoardTag{0, 0.3, 0.0, 0.0}};
      b.pad_size = 0.6;
      landing_sim::CameraConfig cc;
      cc.hfov_deg = hfov;
      RenderedScene scene(b, cc);
      PadDetectorConfig config;  // decimate 2, as config/tag_servo.yaml
      config.use_roi = false;
      config.detector.family = family;
      PadDetector pad_detector(scene.board(), config);
      const BoardVisibility v = boardVisibility(scene.board(), scene.camera(), 16.0);
      const auto found = [&](double h, double yaw) {
        const Frame f = renderFrame(scene, RenderedScene::bodyInPad(0, 0, h, 0, 0, yaw), 3);
        return pad_detector.process(0.0, f.image, scene.camera(), &f.up).pad_found;
      };
      const std::string where = std::string(family) + " hfov " + std::to_string(hfov);
      EXPECT_TRUE(found(v.detect_height, 0.0)) << where << " at " << v.detect_height;
      EXPECT_FALSE(found(2.0 * v.detect_height, 0.0)) << where;
      EXPECT_TRUE(found(v.fit_height, M_PI / 4)) << where << " at " << v.fit_height;
      EXPECT_FALSE(found(0.45 * v.fit_height, 0.0)) << where;
      EXPECT_GT(v.footprint_half_per_m, 0.0);
    }
  }
}

}  // namespace
}  // namespace tag_servo
