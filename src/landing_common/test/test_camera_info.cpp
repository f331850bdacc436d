#include <gtest/gtest.h>

#include "landing_common/ros/camera_info.h"

namespace landing_common {
namespace {

using landing_geometry::PinholeCamera;

TEST(CameraInfo, RoundTripsTheCamera) {
  PinholeCamera c = PinholeCamera::fromFieldOfView(640, 480, 94.0);
  c.distortion = {-0.2, 0.05, 0.001, -0.001, 0.0};
  const sensor_msgs::CameraInfo info = toCameraInfo(c);
  EXPECT_EQ(info.distortion_model, "plumb_bob");
  EXPECT_EQ(info.P[0], c.fx);
  EXPECT_EQ(info.P[3], 0.0);
  PinholeCamera back;
  ASSERT_EQ(fromCameraInfo(info, &back), "");
  EXPECT_EQ(back.width, 640);
  EXPECT_EQ(back.height, 480);
  EXPECT_EQ(back.fx, c.fx);
  EXPECT_EQ(back.fy, c.fy);
  EXPECT_EQ(back.cx, c.cx);
  EXPECT_EQ(back.cy, c.cy);
  EXPECT_EQ(back.distortion, c.distortion);
  c.distortion.assign(8, 0.01);
  EXPECT_EQ(toCameraInfo(c).distortion_model, "rational_polynomial");
  // A fisheye keeps its model both ways.
  c.model = landing_geometry::DistortionModel::kEquidistant;
  c.distortion = {0.02, -0.01, 0.003, -0.001};
  const sensor_msgs::CameraInfo fisheye = toCameraInfo(c);
  EXPECT_EQ(fisheye.distortion_model, "equidistant");
  ASSERT_EQ(fromCameraInfo(fisheye, &back), "");
  EXPECT_EQ(back.model, landing_geometry::DistortionModel::kEquidistant);
  EXPECT_EQ(back.distortion, c.distortion);
  // No distortion: five zeros, as camera drivers publish.
  EXPECT_EQ(toCameraInfo(PinholeCamera::fromFieldOfView(64, 48, 60.0)).D.size(), 5u);
}

TEST(CameraInfo, RefusesWhatItCannotModelAndSaysWhy) {
  sensor_msgs::CameraInfo info = toCameraInfo(PinholeCamera::fromFieldOfView(640, 480, 90.0));
  PinholeCamera out = PinholeCamera::fromFieldOfView(32, 24, 60.0);
  info.distortion_model = "kannala_brandt";
  EXPECT_EQ(fromCameraInfo(info, &out), "unsupported distortion model 'kannala_brandt'");
  info.distortion_model = "equidistant";  // a fisheye has 4 coefficients, not 5
  EXPECT_EQ(fromCameraInfo(info, &out),
            "unsupported number of distortion coefficients (5 for equidistant)");
  info.distortion_model = "plumb_bob";
  info.K[0] = 0.0;  // an uncalibrated camera_info
  EXPECT_EQ(fromCameraInfo(info, &out), "focal length is below 1 px");
  EXPECT_EQ(out.width, 32);  // untouched
  info = sensor_msgs::CameraInfo();
  EXPECT_EQ(fromCameraInfo(info, &out), "image size is zero");
}

}  // namespace
}  // namespace landing_common
