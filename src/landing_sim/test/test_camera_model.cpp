#include <gtest/gtest.h>
#include <visp3/core/vpRxyzVector.h>

#include <cmath>
#include <string>

#include "landing_sim/camera_model.h"
#include "landing_sim/frame_delay_line.h"

namespace landing_sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(CameraModel, PaperIntrinsics) {
  const CameraModel camera(CameraConfig{});  // 640x480, 94 deg
  const vpCameraParameters& cam = camera.intrinsics();
  const double f = 320.0 / std::tan(47.0 * kDeg);
  EXPECT_NEAR(f, 298.4, 0.05);
  EXPECT_NEAR(cam.get_px(), f, 1e-9);
  EXPECT_NEAR(cam.get_py(), f, 1e-9);
  EXPECT_NEAR(cam.get_u0(), 319.5, 1e-12);
  EXPECT_NEAR(cam.get_v0(), 239.5, 1e-12);
  EXPECT_EQ(cam.get_projModel(), vpCameraParameters::perspectiveProjWithoutDistortion);
  // The outer edges of the first and last columns are at +-hfov/2.
  EXPECT_NEAR(std::atan((639.5 - cam.get_u0()) / cam.get_px()), 47.0 * kDeg, 1e-12);
  EXPECT_NEAR(std::atan((-0.5 - cam.get_u0()) / cam.get_px()), -47.0 * kDeg, 1e-12);
}

TEST(CameraModel, RejectsInvalidConfigNamingTheKey) {
  auto message = [](void (*edit)(CameraConfig&)) {
    CameraConfig c;
    edit(c);
    return validateCameraConfig(c);
  };
  EXPECT_EQ(validateCameraConfig(CameraConfig{}), "");
  EXPECT_NE(message([](CameraConfig& c) { c.width = 0; }).find("camera.width"), std::string::npos);
  EXPECT_NE(message([](CameraConfig& c) { c.hfov_deg = 200; }).find("camera.hfov_deg"),
            std::string::npos);
  EXPECT_NE(message([](CameraConfig& c) { c.rate_hz = NAN; }).find("camera.rate_hz"),
            std::string::npos);
  EXPECT_NE(message([](CameraConfig& c) { c.latency_s = -0.1; }).find("camera.latency_s"),
            std::string::npos);
  EXPECT_NE(message([](CameraConfig& c) { c.noise_std = -1; }).find("camera.noise_std"),
            std::string::npos);
  EXPECT_NE(
      message([](CameraConfig& c) { c.mount_rpy_deg[1] = INFINITY; }).find("camera.mount_rpy_deg"),
      std::string::npos);
  CameraConfig bad;
  bad.height = -5;
  EXPECT_THROW(CameraModel{bad}, std::invalid_argument);
}

TEST(CameraModel, OpticalFrameLooksDownWithImageRightAlongVehicleRight) {
  const CameraModel camera(CameraConfig{});
  const vpHomogeneousMatrix bMo = camera.baseToOptical();
  // Optical axes in base_link (FLU): z = down, x = right (-y), y = back (-x).
  const double expected[3][3] = {{0, -1, 0}, {-1, 0, 0}, {0, 0, -1}};
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) EXPECT_NEAR(bMo[i][j], expected[i][j], 1e-12);
  EXPECT_TRUE(bMo.getRotationMatrix().isARotationMatrix());
}

TEST(CameraModel, MountRpyIsFixedAxesRollPitchYaw) {
  CameraConfig c;
  c.mount_rpy_deg = {{10, -20, 30}};
  c.mount_xyz_m = {{0.1, 0.0, -0.05}};
  const CameraModel camera(c);
  // R = Rz(yaw) Ry(pitch) Rx(roll), built from elementary rotations.
  const vpRotationMatrix expected = vpRotationMatrix(vpRxyzVector(0, 0, 30 * kDeg)) *
                                    vpRotationMatrix(vpRxyzVector(0, -20 * kDeg, 0)) *
                                    vpRotationMatrix(vpRxyzVector(10 * kDeg, 0, 0));
  const vpHomogeneousMatrix bMc = camera.baseToCameraLink();
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) EXPECT_NEAR(bMc[i][j], expected[i][j], 1e-12);
  EXPECT_NEAR(bMc[0][3], 0.1, 1e-12);
  EXPECT_NEAR(bMc[2][3], -0.05, 1e-12);
  const vpHomogeneousMatrix bMo = camera.baseToOptical();
  const vpHomogeneousMatrix product = bMc * CameraModel::cameraLinkToOptical();
  for (unsigned i = 0; i < 4; ++i)
    for (unsigned j = 0; j < 4; ++j) EXPECT_NEAR(bMo[i][j], product[i][j], 1e-12);
}

TEST(CameraModel, NoiseIsZeroMeanGaussianOfTheRequestedStd) {
  vpImage<unsigned char> image(480, 640, 128);
  std::mt19937 rng(42);
  CameraModel::addGaussianNoise(image, 4.0, rng);
  double sum = 0, sum2 = 0;
  int within_1std = 0;
  for (unsigned i = 0; i < image.getSize(); ++i) {
    const double e = image.bitmap[i] - 128.0;
    sum += e;
    sum2 += e * e;
    within_1std += std::abs(e) <= 4.0;
  }
  const double n = image.getSize();
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  // Rounding to integers adds 1/12 grey^2 of variance.
  EXPECT_NEAR(std::sqrt(sum2 / n), std::sqrt(16.0 + 1.0 / 12.0), 0.04 * 4.0);
  // Gaussian shape: after rounding, |e| <= 4 means |x| < 4.5 = 1.125 std: 73.9%.
  EXPECT_NEAR(within_1std / n, 0.739, 0.01);

  // Same seed, same noise: the simulator is deterministic.
  vpImage<unsigned char> a(48, 64, 100), b(48, 64, 100);
  std::mt19937 r1(7), r2(7);
  CameraModel::addGaussianNoise(a, 2.0, r1);
  CameraModel::addGaussianNoise(b, 2.0, r2);
  EXPECT_TRUE(a == b);
}

TEST(CameraModel, NoiseClampsAndZeroStdIsIdentity) {
  vpImage<unsigned char> image(100, 100, 0);
  for (unsigned j = 0; j < 100; ++j) image[50][j] = 255;
  std::mt19937 rng(1);
  const vpImage<unsigned char> copy = image;
  CameraModel::addGaussianNoise(image, 0.0, rng);
  EXPECT_TRUE(image == copy);
  CameraModel::addGaussianNoise(image, 30.0, rng);
  int dark_zero = 0, bright_full = 0;
  for (unsigned j = 0; j < 100; ++j) {
    dark_zero += image[10][j] == 0;
    bright_full += image[50][j] == 255;
  }
  // Half of each saturates (no wrap-around): 50 +- a few.
  EXPECT_GT(dark_zero, 30);
  EXPECT_GT(bright_full, 30);
  EXPECT_THROW(CameraModel::addGaussianNoise(image, NAN, rng), std::invalid_argument);
}

TEST(FrameDelayLine, ReleasesEachFrameExactlyWhenDueInOrder) {
  // 8 Hz capture, 0.37 s latency, stepped at 200 Hz like the simulator.
  FrameDelayLine<int> line;
  const double dt = 0.005, latency = 0.37;
  std::vector<std::pair<int, double>> released;  // (frame, release time)
  int next_frame = 0;
  for (int step = 0; step <= 400; ++step) {
    const double now = step * dt;
    if (step % 25 == 0) {
      ASSERT_TRUE(line.push(now, latency, next_frame++));
    }
    for (auto& d : line.popDue(now)) {
      EXPECT_DOUBLE_EQ(d.capture_time, d.frame * 0.125);
      released.push_back({d.frame, now});
    }
  }
  ASSERT_EQ(released.size(), 14u);  // captures at 0..1.625 s are due by 2.0 s
  for (std::size_t i = 0; i < released.size(); ++i) {
    EXPECT_EQ(released[i].first, static_cast<int>(i));
    // Due at 0.37 s after capture = step 74 + 25 i exactly; not a step late.
    EXPECT_NEAR(released[i].second, i * 0.125 + latency, 1e-9);
  }
  EXPECT_EQ(line.size(), 3u);
  EXPECT_NEAR(line.nextDueTime(), 14 * 0.125 + latency, 1e-12);
}

TEST(FrameDelayLine, LatencySpikeDelaysLaterFramesAndBadInputIsRejected) {
  FrameDelayLine<int> line;
  ASSERT_TRUE(line.push(0.0, 1.0, 0));   // a spike
  ASSERT_TRUE(line.push(0.1, 0.37, 1));  // due at 0.47, but may not overtake frame 0
  EXPECT_TRUE(line.popDue(0.5).empty());
  const auto out = line.popDue(1.0);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].frame, 0);
  EXPECT_EQ(out[1].frame, 1);
  EXPECT_DOUBLE_EQ(out[1].capture_time, 0.1);

  EXPECT_FALSE(line.push(0.05, 0.37, 2));  // older than the last capture
  EXPECT_FALSE(line.push(NAN, 0.37, 3));
  EXPECT_FALSE(line.push(2.0, -0.1, 4));
  EXPECT_TRUE(line.empty());
  EXPECT_TRUE(std::isnan(line.nextDueTime()));
  line.clear();
  EXPECT_TRUE(line.push(0.0, 0.0, 5));  // after a reset, time may restart
  EXPECT_EQ(line.popDue(0.0).size(), 1u);
}

}  // namespace
}  // namespace landing_sim

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
