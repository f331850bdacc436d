#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "landing_geometry/camera.h"
#include "landing_geometry/frames.h"

namespace landing_geometry {
namespace {

TEST(PinholeCamera, FromFieldOfViewSpansTheOuterPixelEdges) {
  const PinholeCamera c = PinholeCamera::fromFieldOfView(640, 480, 94.0);  // the paper's
  EXPECT_TRUE(c.valid()) << c.invalidReason();
  EXPECT_DOUBLE_EQ(c.fx, c.fy);
  EXPECT_DOUBLE_EQ(c.cx, 319.5);
  EXPECT_DOUBLE_EQ(c.cy, 239.5);
  // The ray at half the field of view meets the outer edge of the last column (639.5).
  const double half = 47.0 * M_PI / 180.0;
  EXPECT_NEAR(c.project({std::tan(half), 0.0, 1.0}).x(), 639.5, 1e-9);
  EXPECT_NEAR(c.project({-std::tan(half), 0.0, 1.0}).x(), -0.5, 1e-9);
  EXPECT_FALSE(c.hasDistortion());
}

TEST(PinholeCamera, InvalidOnesSayWhy) {
  const PinholeCamera good = PinholeCamera::fromFieldOfView(640, 480, 90.0);
  PinholeCamera c = good;
  c.width = 0;
  EXPECT_EQ(c.invalidReason(), "image size is zero");
  c = good;
  c.cy = std::nan("");
  EXPECT_EQ(c.invalidReason(), "intrinsics are not finite");
  c = good;
  c.fy = 1e-300;  // fuzz_detector's crash: ViSP threw on a denormal focal length
  EXPECT_EQ(c.invalidReason(), "focal length is below 1 px");
  c = good;
  c.distortion = {0.1, 0.0, 0.0};
  EXPECT_EQ(c.invalidReason(), "unsupported number of distortion coefficients (3 for plumb_bob)");
  c.model = DistortionModel::kEquidistant;
  c.distortion = {0.1, 0.0, 0.0, 0.0, 0.0};
  EXPECT_EQ(c.invalidReason(), "unsupported number of distortion coefficients (5 for equidistant)");
  c.model = DistortionModel::kPlumbBob;
  c.distortion = {0.1, 0.0, 0.0, std::nan("")};
  EXPECT_EQ(c.invalidReason(), "distortion coefficients are not finite");
  c.distortion = {0.0, 0.0, 0.0, 0.0, 0.0};
  EXPECT_TRUE(c.valid());
  EXPECT_FALSE(c.hasDistortion());
}

TEST(PinholeCamera, DistortionFollowsOpenCvsModel) {
  PinholeCamera c = PinholeCamera::fromFieldOfView(640, 480, 90.0);  // f = 320
  c.distortion = {-0.2, 0.05, 0.001, -0.002, 0.01};
  // A normalised point (0.5, -0.25), worked by hand: r2 = 0.3125,
  // radial = 1 - 0.2 r2 + 0.05 r2^2 + 0.01 r2^3, tangential 2 p1 x y + p2 (r2 + 2 x^2) and
  // p1 (r2 + 2 y^2) + 2 p2 x y.
  const double x = 0.5, y = -0.25, r2 = x * x + y * y;
  const double radial = 1 - 0.2 * r2 + 0.05 * r2 * r2 + 0.01 * r2 * r2 * r2;
  const double xd = x * radial + 2 * 0.001 * x * y - 0.002 * (r2 + 2 * x * x);
  const double yd = y * radial + 0.001 * (r2 + 2 * y * y) + 2 * -0.002 * x * y;
  const Eigen::Vector2d raw = c.distortPoint({c.cx + c.fx * x, c.cy + c.fy * y});
  EXPECT_NEAR(raw.x(), c.cx + c.fx * xd, 1e-9);
  EXPECT_NEAR(raw.y(), c.cy + c.fy * yd, 1e-9);
}

// The worst |distort(undistort(raw)) - raw| (px) over a grid of the whole image.
double worstRoundTrip(const PinholeCamera& c) {
  double worst = 0.0;
  for (double u = -0.5; u <= c.width - 0.5; u += c.width / 40.0) {
    for (double v = -0.5; v <= c.height - 0.5; v += c.height / 30.0) {
      const Eigen::Vector2d raw(u, v);
      worst = std::max(worst, (c.distortPoint(c.undistortPoint(raw)) - raw).norm());
    }
  }
  return worst;
}

TEST(PinholeCamera, UndistortInvertsDistortOverTheWholeImage) {
  // A strong barrel lens, monotonic out to the image corners: the ideal corner lies at
  // 1.5 f from the centre where the raw one is at 1.25 f, and the fixed point contracts by
  // only ~0.8 per step there.
  PinholeCamera c = PinholeCamera::fromFieldOfView(640, 480, 90.0);
  c.distortion = {-0.3, 0.1, 0.0005, -0.0003, 0.0};
  EXPECT_LT(worstRoundTrip(c), 1e-6);
  // The rational model (8 coefficients; monotonic out to 3 f, the raw corner at 1.25 f).
  c.distortion = {-0.1, 0.01, 0.0002, 0.0001, 0.0, 0.05, 0.0, 0.0};
  EXPECT_LT(worstRoundTrip(c), 1e-6);
  // And the other way: an ideal point comes back from its raw pixel.
  const Eigen::Vector2d ideal(100.0, 50.0);
  EXPECT_LT((c.undistortPoint(c.distortPoint(ideal)) - ideal).norm(), 1e-6);
}

// OpenCV's fisheye model: theta_d = theta (1 + k1 theta^2 + ...), by hand; a 94 deg
// fisheye (f such that the image's half width is 47 deg of ray angle) round-trips over its
// whole image.
TEST(PinholeCamera, EquidistantIsOpenCvsFisheye) {
  PinholeCamera c;
  c.width = 640;
  c.height = 480;
  c.fx = c.fy = 320.0 / (47.0 * M_PI / 180.0);  // ~390 px: 47 deg at the image's edge
  c.cx = 319.5;
  c.cy = 239.5;
  c.model = DistortionModel::kEquidistant;
  c.distortion = {0.0, 0.0, 0.0, 0.0};
  ASSERT_TRUE(c.valid()) << c.invalidReason();
  // k = 0 is the ideal equidistant lens: a ray at 47 deg lands at f * 47 deg = 320 px.
  const double a = std::tan(47.0 * M_PI / 180.0);
  c.distortion = {1e-12, 0.0, 0.0, 0.0};  // "has distortion", numerically none
  EXPECT_NEAR(c.distortPoint({c.cx + c.fx * a, c.cy}).x(), c.cx + 320.0, 1e-6);
  c.distortion = {-0.01, 0.002, -0.0005, 0.0001};
  const double theta = std::atan(std::hypot(0.4, 0.3)), t2 = theta * theta;
  const double theta_d = theta * (1 - 0.01 * t2 + 0.002 * t2 * t2 - 0.0005 * t2 * t2 * t2 +
                                  0.0001 * t2 * t2 * t2 * t2);
  const Eigen::Vector2d raw = c.distortPoint({c.cx + c.fx * 0.4, c.cy + c.fy * 0.3});
  EXPECT_NEAR(raw.x(), c.cx + c.fx * 0.4 * theta_d / 0.5, 1e-9);
  EXPECT_NEAR(raw.y(), c.cy + c.fy * 0.3 * theta_d / 0.5, 1e-9);
  EXPECT_LT(worstRoundTrip(c), 1e-6);
  EXPECT_EQ(std::string(distortionModelName(c.model)), "equidistant");
  DistortionModel m = DistortionModel::kPlumbBob;
  EXPECT_TRUE(distortionModelOf("rational_polynomial", &m));
  EXPECT_EQ(m, DistortionModel::kRationalPolynomial);
  EXPECT_FALSE(distortionModelOf("fisheye", &m));
}

TEST(Frames, DownwardCameraLooksDownWithImageRightAlongVehicleRight) {
  const Eigen::Isometry3d T = downwardOpticalInCameraLink();
  EXPECT_TRUE((T.linear() * Eigen::Vector3d::UnitZ()).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE((T.linear() * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_TRUE((T.linear() * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
}

TEST(Frames, MountAnglesAreRosRollPitchYaw) {
  const Eigen::Isometry3d T = mountInBase({0.0, 90.0, 0.0}, {0.1, 0.0, -0.05});
  // Pitch +90 deg about y turns camera_link x onto base_link -z.
  EXPECT_TRUE((T.linear() * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(T.translation().isApprox(Eigen::Vector3d(0.1, 0.0, -0.05)));
  const Eigen::Matrix3d R = rotationYawPitchRoll(0.3, -0.2, 0.1);
  const Eigen::Matrix3d expect = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()))
                                     .toRotationMatrix();
  EXPECT_TRUE(R.isApprox(expect, 1e-12));
}

}  // namespace
}  // namespace landing_geometry
