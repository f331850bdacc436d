// Image-free parts of the core: frames (eq. 9-10), flip resolution on synthetic
// poses, ROI prediction, encodings, board parsing, camera model, JSON.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <vector>

#include "tag_servo/attitude_history.h"
#include "tag_servo/board_visibility.h"
#include "tag_servo/camera_model.h"
#include "tag_servo/frames.h"
#include "tag_servo/image_convert.h"
#include "tag_servo/json_output.h"
#include "tag_servo/missing_tags.h"
#include "tag_servo/pad_board.h"
#include "tag_servo/pad_pose.h"
#include "tag_servo/roi_predictor.h"

namespace tag_servo {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A distortion-free camera of focal length f (px) with the principal point at the centre.
CameraModel centredCamera(int width, int height, double f) {
  CameraModel cam;
  cam.width = width;
  cam.height = height;
  cam.fx = cam.fy = f;
  cam.cx = (width - 1) / 2.0;
  cam.cy = (height - 1) / 2.0;
  return cam;
}

CameraModel testCamera() { return centredCamera(640, 480, 320.0 / std::tan(47.0 * kDeg)); }

// Downward optical frame in base_stabilized (docs/integration.md): columns of
// R(camera_link <- optical) are (0,-1,0), (-1,0,0), (0,0,-1).
Eigen::Isometry3d downwardCamera() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  return T;
}

// A tag lying flat, seen from `height` by the downward camera tilted by `tilt`
// about the camera x axis, with the tag centre at (x, y) in the camera frame.
vpHomogeneousMatrix flatTag(double x, double y, double height, double tilt) {
  // Level camera: tag frame (x right, y down, z into the tag) = camera axes.
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, height);
  const Eigen::Isometry3d tilt_cam(Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()));
  return toVisp(tilt_cam * T);
}

// The board's heights from its printed outlines and the camera: the smallest tag's fit
// height, the largest tag's decode height, per family's white border.
TEST(BoardVisibility, HeightsFollowFromTheOutlinesAndTheFocalLength) {
  const CameraModel cam = centredCamera(640, 480, 320.0);  // 90 deg horizontal
  PadBoard board;
  board.family = "tag36h11";
  board.tags = {{0, 0.4, 0.0, 0.0}, {1, 0.08, 0.3, 0.0}};
  const BoardVisibility v = boardVisibility(board, cam, 16.0);
  // Tag 0: printed half 0.25 m, corner radius 0.25 * sqrt(2); inscribed circle 240 px.
  const double fit0 = 0.25 * std::sqrt(2.0) * 320.0 / 240.0;
  // Tag 1: printed half 0.05 m at x = 0.3 m: farthest corner (0.35, 0.05).
  const double fit1 = std::hypot(0.35, 0.05) * 320.0 / 240.0;
  EXPECT_NEAR(v.fit_height, std::min(fit0, fit1), 1e-9);
  EXPECT_NEAR(v.detect_height, 320.0 * 0.4 / 16.0, 1e-9);  // the large tag, 16 px
  EXPECT_NEAR(v.footprint_half_per_m, 240.0 / 320.0, 1e-9);
  // tag16h5's border is wider (8 of 6 bits): a higher fit height for the same size.
  board.family = "tag16h5";
  EXPECT_GT(boardVisibility(board, cam, 16.0).fit_height, v.fit_height);
}

// The board cross-checks its detections: random_002 of `make eval-random SEED=11` (a
// tag16h5 board of 0.325 m with tags of 0.089 and 0.057 m, a 640x480 camera of 73 deg)
// decoded a false tag 10 at 4 m, where tag 0 spans 35 px in the middle of the image.
TEST(MissingTags, ALargerTagWhollyInViewAndNotFoundContradictsThePose) {
  const CameraModel cam = centredCamera(640, 480, 435.6);
  PadBoard board;
  board.family = "tag16h5";
  board.tags = {{0, 0.325, 0.0, 0.0}, {10, 0.089, 0.0, -0.296}, {11, 0.057, -0.275, 0.0}};
  // A level pad `h` below the camera, its centre (tag 0's) at (x, y) in the camera frame.
  const vpHomogeneousMatrix t_m_p = tagToPad(board, board.tags[0]).inverse();
  const auto padAt = [&](double x, double y, double h) { return flatTag(x, y, h, 0.0) * t_m_p; };
  const MissingTagConfig config;  // 16 px, ratio 2
  const std::string why =
      missingTagContradiction(board, padAt(0.0, 0.0, 4.0), {10}, cam, Roi(), config);
  EXPECT_NE(why.find("board tag 0"), std::string::npos) << why;
  EXPECT_NE(why.find("35 px"), std::string::npos) << why;  // 0.325 m * 435.6 px / 4 m
  // Found tag 0: the small ones are smaller than it, their absence says nothing.
  EXPECT_EQ(missingTagContradiction(board, padAt(0.0, 0.0, 4.0), {0}, cam, Roi(), config), "");
  EXPECT_EQ(missingTagContradiction(board, padAt(0.0, 0.0, 4.0), {0, 10, 11}, cam, Roi(), config),
            "");
  // Tag 0 outside the region searched (an ROI around tag 10 only): nothing to expect.
  const Roi around_tag10{300, 250, 50, 50};
  EXPECT_EQ(missingTagContradiction(board, padAt(0.0, 0.0, 4.0), {10}, cam, around_tag10, config),
            "");
  // Tag 0 partly out of the image (the pad at its edge): it may well be missed.
  EXPECT_EQ(missingTagContradiction(board, padAt(2.9, 0.0, 4.0), {10}, cam, Roi(), config), "");
  EXPECT_NE(missingTagContradiction(board, padAt(2.4, 0.0, 4.0), {10}, cam, Roi(), config), "");
  // Near touchdown tag 0 no longer fits the image (at 0.4 m its printed outline spans
  // 472 of the 480 rows, within the margin): the small tags alone are expected.
  EXPECT_EQ(missingTagContradiction(board, padAt(0.0, 0.0, 0.4), {10, 11}, cam, Roi(), config), "");
  EXPECT_NE(missingTagContradiction(board, padAt(0.0, 0.0, 0.7), {10, 11}, cam, Roi(), config), "");
  // Far away tag 0 is below min_tag_px (14 px at 10 m): it may not decode.
  EXPECT_EQ(missingTagContradiction(board, padAt(0.0, 0.0, 10.0), {10}, cam, Roi(), config), "");
  // Tag 0 is 3.7 times tag 10: a ratio of 4 asks more, 0 turns the check off.
  MissingTagConfig strict = config;
  strict.ratio = 4.0;
  EXPECT_EQ(missingTagContradiction(board, padAt(0.0, 0.0, 4.0), {10}, cam, Roi(), strict), "");
  strict.ratio = 0.0;
  EXPECT_EQ(missingTagContradiction(board, padAt(0.0, 0.0, 4.0), {10}, cam, Roi(), strict), "");
  EXPECT_EQ(strict.invalidReason(), "");
  strict.ratio = 0.5;
  EXPECT_NE(strict.invalidReason(), "");
}

TEST(Frames, Equation10MatchesThePaperMatrix) {
  const double phi = 0.3, theta = -0.2, psi = 0.1;  // yaw, pitch, roll
  const Eigen::Matrix3d R = rotationYawPitchRoll(phi, theta, psi);
  const double cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(theta), st = std::sin(theta),
               cp = std::cos(psi), sp = std::sin(psi);
  Eigen::Matrix3d paper;
  paper << cf * ct, cf * st * sp - sf * cp, cf * st * cp + sf * sp,  //
      sf * ct, sf * st * sp + cf * cp, sf * st * cp - cf * sp,       //
      -st, ct * sp, ct * cp;
  EXPECT_LT((R - paper).norm(), 1e-12);
}

TEST(Frames, StabilizedFrameKeepsHeadingAndRemovesRollPitch) {
  const Eigen::Quaterniond q(rotationYawPitchRoll(1.2, 0.2, -0.15));
  EXPECT_NEAR(yawOf(q), 1.2, 1e-12);
  const Eigen::Quaterniond world_stab = q * stabilizedInBody(q);
  const Eigen::Vector3d z = world_stab * Eigen::Vector3d::UnitZ();
  EXPECT_LT((z - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_NEAR(yawOf(world_stab), 1.2, 1e-12);
}

TEST(Frames, Equation9AndUpDirection) {
  Eigen::Isometry3d T = downwardCamera();
  T.translation() = Eigen::Vector3d(0.1, 0.0, -0.05);
  // A pad 3 m below the lens, 0.5 m to the image right = vehicle right (-y).
  const Eigen::Vector3d p = cameraToBody(T, {0.5, 0.0, 3.0});
  EXPECT_LT((p - Eigen::Vector3d(0.1, -0.5, -3.05)).norm(), 1e-12);
  // Looking straight down, up is towards the camera: -z optical.
  EXPECT_LT((upInCamera(T) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
}

TEST(Flip, GravityPicksTheLevelSolutionWhenResidualsTie) {
  const Eigen::Isometry3d T = downwardCamera();
  const Eigen::Vector3d up = upInCamera(T);
  // The ambiguous pair seen overhead: the true (level) pad and a mirror tilted 20 deg.
  const std::vector<PoseCandidate> cands = {{flatTag(0.2, 0.1, 4.0, 20 * kDeg), 0.30},
                                            {flatTag(0.2, 0.1, 4.0, 0.0), 0.32}};
  PoseConfig config;
  double tilt = -1.0;
  EXPECT_EQ(chooseFlip(cands, &up, config, &tilt), 1);
  EXPECT_NEAR(tilt, 0.0, 1e-9);
  // Without an attitude the lower residual wins.
  EXPECT_EQ(chooseFlip(cands, nullptr, config), 0);
}

TEST(Flip, ClearlyWorseResidualLosesEvenIfLevel) {
  const Eigen::Vector3d up = upInCamera(downwardCamera());
  const std::vector<PoseCandidate> cands = {{flatTag(0, 0, 2.0, 15 * kDeg), 0.2},
                                            {flatTag(0, 0, 2.0, 0.0), 4.0}};
  EXPECT_EQ(chooseFlip(cands, &up, PoseConfig()), 0);
}

TEST(Flip, FollowsTheVehicleAttitude) {
  // The vehicle pitched by 20 deg: a level pad appears tilted by 20 deg in the image
  // and the face-on solution (the one a residual cannot tell apart) is the wrong one.
  Eigen::Isometry3d T = downwardCamera();
  T.linear() = rotationYawPitchRoll(0.0, 20 * kDeg, 0.0) * T.linear();
  const Eigen::Vector3d up = upInCamera(T);
  // A level pad's tag frame has the down camera's orientation in base_stabilized.
  Eigen::Isometry3d level = Eigen::Isometry3d::Identity();
  level.linear() = T.linear().transpose() * downwardCamera().linear();
  level.translation() = Eigen::Vector3d(0, 0, 3);
  EXPECT_NEAR(padTilt(toVisp(level), up), 0.0, 1e-9);
  EXPECT_NEAR(padTilt(flatTag(0, 0, 3, 0), up), 20 * kDeg, 1e-9);
  Eigen::Isometry3d mirror = level;
  mirror.linear() = level.linear().transpose();  // the other side of face-on
  const std::vector<PoseCandidate> cands = {{toVisp(mirror), 0.29}, {toVisp(level), 0.3}};
  EXPECT_EQ(chooseFlip(cands, &up, PoseConfig()), 1);
}

TEST(Flip, RejectsWhenNoSolutionIsLevel) {
  const Eigen::Vector3d up = upInCamera(downwardCamera());
  const std::vector<PoseCandidate> cands = {{flatTag(0, 0, 2.0, 60 * kDeg), 0.2},
                                            {flatTag(0, 0, 2.0, -70 * kDeg), 0.2}};
  EXPECT_EQ(chooseFlip(cands, &up, PoseConfig()), -1);
  EXPECT_EQ(chooseFlip({}, &up, PoseConfig()), -1);
}

TEST(Roi, PredictsTheBoardWithMarginAndFallsBack) {
  const CameraModel cam = testCamera();
  RoiConfig config;
  config.margin = 0.5;
  RoiPredictor roi{config};
  PadBoard board;
  board.tags = {PadTag{0, 0.48, 0.0, 0.0}};  // printed: 0.6 m square
  const std::vector<Eigen::Vector3d> outline = board.outline();
  EXPECT_TRUE(roi.predict(0.0, cam, outline).fullFrame());
  roi.update(0.0, flatTag(0.0, 0.0, 4.0, 0.0));
  double depth = 0.0;
  const Roi r = roi.predict(0.1, cam, outline, &depth);
  ASSERT_FALSE(r.fullFrame());
  EXPECT_NEAR(depth, 4.0, 1e-9);
  // The board spans 0.6 * f / 4 px, plus 50 % and 16 px each side.
  const double span = 0.6 * cam.fx / 4.0;
  EXPECT_NEAR(r.width, span * 2.0 + 32.0, 3.0);
  EXPECT_NEAR(r.x + r.width / 2.0, cam.cx, 2.0);
  // Moving 1 m/s along the image x: the ROI leads by v * dt.
  roi.update(0.2, flatTag(0.2, 0.0, 4.0, 0.0));
  const Roi moved = roi.predict(0.4, cam, outline);
  ASSERT_FALSE(moved.fullFrame());
  EXPECT_NEAR(moved.x + moved.width / 2.0, cam.cx + 0.4 * cam.fx / 4.0, 3.0);
  // Too old, or too close (board larger than the view): the full frame.
  EXPECT_TRUE(roi.predict(2.0, cam, outline).fullFrame());
  roi.update(0.5, flatTag(0.0, 0.0, 0.4, 0.0));
  EXPECT_TRUE(roi.predict(0.55, cam, outline).fullFrame());
}

TEST(ImageConvert, ConvertsSupportedEncodingsAndRejectsOthers) {
  const int w = 16, h = 16;
  std::vector<std::uint8_t> rgb(w * h * 3);
  for (int i = 0; i < w * h; ++i) {
    rgb[3 * i] = 200;
    rgb[3 * i + 1] = 100;
    rgb[3 * i + 2] = 10;
  }
  vpImage<unsigned char> out;
  RawImage raw{rgb.data(), rgb.size(), w, h, static_cast<std::size_t>(w * 3), "rgb8"};
  ASSERT_EQ(toMono8(raw, out), "");
  EXPECT_EQ(out[3][4], (77 * 200 + 150 * 100 + 29 * 10) >> 8);
  raw.encoding = "bgr8";
  ASSERT_EQ(toMono8(raw, out), "");
  EXPECT_EQ(out[3][4], (77 * 10 + 150 * 100 + 29 * 200) >> 8);

  std::vector<std::uint8_t> mono16(w * h * 2);
  for (int i = 0; i < w * h; ++i) {
    mono16[2 * i] = 0x34;  // little endian 0x1234
    mono16[2 * i + 1] = 0x12;
  }
  RawImage raw16{mono16.data(), mono16.size(), w, h, static_cast<std::size_t>(w * 2), "mono16"};
  ASSERT_EQ(toMono8(raw16, out), "");
  EXPECT_EQ(out[0][0], 0x12);

  raw.encoding = "yuv422";
  EXPECT_NE(toMono8(raw, out).find("unsupported image encoding"), std::string::npos);
  raw.encoding = "rgb8";
  raw.width = 8;
  EXPECT_NE(toMono8(raw, out).find("too small"), std::string::npos);
  raw.width = w;
  raw.size = 10;
  EXPECT_NE(toMono8(raw, out).find("shorter"), std::string::npos);
}

// The board itself is landing_geometry's (test_landing_geometry_board); here its tag frame
// as ViSP's matrix, which the pose estimator composes with.
TEST(PadBoard, TheTagFrameAsVispsMatrix) {
  const PadBoard b = parseBoard(
      "family: tag36h11\npad_size: 0.6\n"
      "tags: [{id: 0, size: 0.38}, {id: 3, size: 0.06, x: 0.2, y: -0.2}]\n");
  // 180 deg about x, at the tag centre.
  const Eigen::Isometry3d T = toEigen(tagToPad(b, *b.find(3)));
  EXPECT_LT((T * Eigen::Vector3d(0, 0, 1) - Eigen::Vector3d(0.2, -0.2, -1)).norm(), 1e-12);
}

TEST(CameraModel, ValidatesAndUndistorts) {
  CameraModel cam = testCamera();
  EXPECT_TRUE(cam.valid());
  CameraModel zero = cam;
  zero.fx = 0.0;
  EXPECT_FALSE(zero.valid());
  CameraModel nan = cam;
  nan.cy = std::nan("");
  EXPECT_FALSE(nan.valid());
  // fuzz_detector's crash: a positive but denormal focal length passed and ViSP threw.
  CameraModel tiny = cam;
  tiny.fy = 1e-300;
  EXPECT_EQ(tiny.invalidReason(), "focal length is below 1 px");
  cam.distortion = {-0.2, 0.05, 0.001, -0.001, 0.0};
  EXPECT_TRUE(cam.hasDistortion());
  // Distort known ideal points with OpenCV, then undistort them back.
  const cv::Matx33d K(cam.fx, 0, cam.cx, 0, cam.fy, cam.cy, 0, 0, 1);
  std::vector<cv::Point3d> rays = {{0.3, -0.2, 1.0}, {-0.5, 0.4, 1.0}};
  std::vector<cv::Point2d> distorted;
  cv::projectPoints(rays, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, cam.distortion, distorted);
  const auto ideal =
      cam.undistort({{distorted[0].x, distorted[0].y}, {distorted[1].x, distorted[1].y}});
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const Eigen::Vector2d expect = cam.project({rays[i].x, rays[i].y, 1.0});
    EXPECT_LT((ideal[i] - expect).norm(), 0.01);
  }
}

TEST(Json, PrintsTheContractFormat) {
  TagObservation obs;
  obs.id = 7;
  obs.corners = {Eigen::Vector2d(1, 2), Eigen::Vector2d(3, 4), Eigen::Vector2d(5, 6),
                 Eigen::Vector2d(7.5, 8)};
  EXPECT_EQ(detectionJson(obs, nullptr),
            "{\"id\": 7, \"corners\": [[1, 2], [3, 4], [5, 6], [7.5, 8]]}");
  PoseCandidate pc{flatTag(0.1, 0.0, 2.0, 0.0), 0.25};
  EXPECT_EQ(detectionJson(obs, &pc),
            "{\"id\": 7, \"corners\": [[1, 2], [3, 4], [5, 6], [7.5, 8]], \"pose\": {\"t\": "
            "[0.1, 0, 2], \"q\": [0, 0, 0, 1]}, \"residual\": 0.25}");
}

// fuzz_detector (make fuzz) found this: a tag seen obliquely (a sheared rendering, up tilted
// 17 deg) whose free pose fits within max_residual_px (1.25 px) while its level pose does not
// (4.12 px) but stays within the flip plausibility bound (3 x 1.25 + 0.5 px). The level pose
// replaced the free one and the measurement went out with a residual above
// max_residual_px. The fuzzer's observation of tag 0 (its second frame) as the detector gave
// it: the level pose may only replace the free one when it meets max_residual_px too.
TEST(PadPose, FuzzRegressionLevelPoseMustMeetMaxResidual) {
  const CameraModel cam = centredCamera(200, 150, 200.0);
  PadBoard board;
  board.pad_size = 1.0;
  board.tags = {{0, 0.38, 0.0, 0.0}, {1, 0.08, 0.3, 0.3}, {2, 0.04, -0.3, 0.3}};
  TagObservation obs;
  obs.id = 0;
  obs.size = 0.38;
  const double corners[4][2] = {{76.812301635742202, 45.604194641113281},
                                {116.80847930908202, 45.616954803466797},
                                {102.83672332763672, 5.4854602813720659},
                                {62.829509735107429, 5.3757119178772017}};
  const double points[4][2] = {{-0.19, 0.19}, {0.19, 0.19}, {0.19, -0.19}, {-0.19, -0.19}};
  for (int k = 0; k < 4; ++k) {
    obs.corners_raw[k] = obs.corners[k] = {corners[k][0], corners[k][1]};
    obs.points_tag[k] = {points[k][0], points[k][1], 0.0};
  }
  const double poses[2][12] = {
      {0.83534702019308715, 0.30782098280870684, -0.45545757035887724, -0.070502529630376426,
       -0.13186996237403073, 0.91653819653237867, 0.37758184188417382, -0.40497635635049323,
       0.53367187379325287, -0.25535069383076958, 0.80621979278739075, 1.633574512260199},
      {0.8725422843015227, 0.26718351606279334, 0.40900236044576044, -0.083738928996594714,
       0.11908238848323476, 0.69562597442983476, -0.70846586964487668, -0.38763097015069853,
       -0.47380306759138718, 0.66687140622676722, 0.57514622549237426, 1.6348974884315914}};
  const double residuals[2] = {1.2469517365094362, 1.6271531816372087};
  for (int c = 0; c < 2; ++c) {
    PoseCandidate pc;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 4; ++j) pc.cMt[i][j] = poses[c][4 * i + j];
    }
    pc.residual_px = residuals[c];
    obs.candidates.push_back(pc);
  }
  const Eigen::Vector3d up = Eigen::Vector3d(300, 0, -1000).normalized();
  const PoseConfig config;
  const PadPoseEstimator estimator(board, config);
  PadMeasurement m;
  std::string why;
  ASSERT_TRUE(estimator.estimate({obs}, cam, &up, &m, &why)) << why;
  EXPECT_LE(m.residual_px, config.max_residual_px);
  EXPECT_NEAR(m.residual_px, residuals[0], 1e-6);  // the free pose, kept
  EXPECT_TRUE(toEigen(m.cMp).matrix().allFinite());
}

}  // namespace
}  // namespace tag_servo

namespace tag_servo {
namespace {

TEST(AttitudeHistory, InterpolatesYawAcrossTheWrap) {
  AttitudeHistory h(2.0, /*max_gap_s=*/1.0);
  double yaw = 0.0;
  EXPECT_FALSE(h.yawAt(0.0, &yaw));
  h.add(0.0, Eigen::Quaterniond(rotationYawPitchRoll(M_PI - 0.1, 0.1, 0.0)));
  h.add(1.0, Eigen::Quaterniond(rotationYawPitchRoll(-M_PI + 0.1, -0.1, 0.0)));
  ASSERT_TRUE(h.yawAt(0.5, &yaw));
  EXPECT_NEAR(std::abs(yaw), M_PI, 1e-9);
  ASSERT_TRUE(h.yawAt(0.25, &yaw));
  EXPECT_NEAR(yaw, M_PI - 0.05, 1e-3);  // slerp: nearly linear in yaw
  EXPECT_FALSE(h.yawAt(1.2, &yaw));     // beyond the newest sample: not known yet
  EXPECT_FALSE(h.yawAt(-0.5, &yaw));
  h.add(0.5, Eigen::Quaterniond::Identity());  // late: kept in order, the newest stays
  ASSERT_TRUE(h.latestYaw(&yaw));
  EXPECT_NEAR(yaw, -M_PI + 0.1, 1e-9);
}

// The attitude at a capture is only known once a sample at or after it has arrived: the
// newest sample is not held forward (an image processed before the next IMU sample would
// get another attitude than the same image processed after it), and it is not held
// backward either.
TEST(AttitudeHistory, KnowsOnlyBracketedStamps) {
  AttitudeHistory h(2.0, /*max_gap_s=*/0.05);
  const Eigen::Quaterniond level = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond tilted(rotationYawPitchRoll(0.0, 0.2, 0.0));
  Eigen::Quaterniond q;
  EXPECT_TRUE(h.add(1.00, level));
  EXPECT_TRUE(h.add(1.01, tilted));
  EXPECT_DOUBLE_EQ(h.newest(), 1.01);
  EXPECT_FALSE(h.attitudeAt(1.011, &q));  // after the newest: wait for the next sample
  EXPECT_FALSE(h.attitudeAt(0.999, &q));  // before the oldest
  ASSERT_TRUE(h.attitudeAt(1.01, &q));
  EXPECT_TRUE(q.isApprox(tilted));
  ASSERT_TRUE(h.attitudeAt(1.005, &q));
  EXPECT_TRUE(q.isApprox(level.slerp(0.5, tilted)));
  EXPECT_FALSE(h.add(1.01, level));  // duplicate stamp
  EXPECT_TRUE(h.add(1.20, level));   // after a 0.19 s dropout
  EXPECT_FALSE(h.attitudeAt(1.10, &q)) << "interpolated across an IMU dropout";
  EXPECT_TRUE(h.attitudeAt(1.20, &q));
  EXPECT_FALSE(h.add(std::nan(""), level));
  // A late sample fills in; it does not block the samples after it.
  EXPECT_TRUE(h.add(1.16, tilted));
  EXPECT_TRUE(h.attitudeAt(1.18, &q));
  EXPECT_TRUE(h.add(1.21, tilted));
  EXPECT_DOUBLE_EQ(h.newest(), 1.21);
}

}  // namespace
}  // namespace tag_servo

namespace tag_servo {
namespace {

TEST(LevelPose, RecoversTheLevelPoseFromATiltedStart) {
  const CameraModel cam = testCamera();
  const Eigen::Vector3d up = upInCamera(downwardCamera());
  // A level pad 5 m below, yawed by 0.4 rad: its corners, exactly projected.
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
  truth.linear() = Eigen::AngleAxisd(0.4, up).toRotationMatrix() *
                   toEigen(flatTag(0, 0, 0, 0)).linear() *
                   Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  truth.translation() = Eigen::Vector3d(0.7, -0.3, 5.0);
  std::vector<Eigen::Vector3d> points = {
      {-0.19, -0.19, 0}, {0.19, -0.19, 0}, {0.19, 0.19, 0}, {-0.19, 0.19, 0}};
  std::vector<Eigen::Vector2d> pixels;
  for (const auto& p : points) pixels.push_back(cam.project(truth * p));
  // Start 15 deg tilted, 0.1 rad off in heading and 10 cm off.
  Eigen::Isometry3d start = truth;
  start.linear() = Eigen::AngleAxisd(15 * kDeg, Eigen::Vector3d::UnitX()).toRotationMatrix() *
                   Eigen::AngleAxisd(0.1, up).toRotationMatrix() * truth.linear();
  start.translation() += Eigen::Vector3d(0.1, 0.05, -0.1);
  const vpHomogeneousMatrix level = refineLevelPose(cam, toVisp(start), up, points, pixels);
  EXPECT_LT(translationDistance(level, toVisp(truth)), 1e-6);
  EXPECT_LT(rotationDistance(level, toVisp(truth)), 1e-6);
  EXPECT_LT(reprojectionRms(cam, level, points, pixels), 1e-6);
}

}  // namespace
}  // namespace tag_servo
