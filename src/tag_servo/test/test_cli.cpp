// tag_servo_detect on a rendered PNG, as a user runs it on a photo.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <string>

#include "rendered_scene.h"
#include "tag_servo/frames.h"

namespace tag_servo {
namespace {

struct CliRun {
  int status = -1;
  std::string out;
};

CliRun run(const std::string& args) {
  CliRun r;
  const std::string cmd = std::string(TAG_SERVO_DETECT) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof(buf), p) != nullptr) r.out += buf;
  const int status = pclose(p);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    // The pad 0.4 m right of and 0.2 m behind a vehicle hovering 2 m above it.
    pMc_ = scene_.cameraInPad(RenderedScene::bodyInPad(-0.4, 0.2, 2.0));
    std::mt19937 rng(4);
    vpImage<unsigned char> image;
    scene_.render(pMc_, 2.0, rng, image);
    cv::Mat mat(image.getHeight(), image.getWidth(), CV_8UC1, image.bitmap);
    png_ = ::testing::TempDir() + "tag_servo_cli.png";
    ASSERT_TRUE(cv::imwrite(png_, mat));
  }
  RenderedScene scene_{landing_sim::paperBoard()};
  vpHomogeneousMatrix pMc_;
  std::string png_;
};

TEST_F(Cli, PrintsCornersAndPoseAsJson) {
  const CameraModel cam = scene_.camera();
  char intrinsics[256];
  std::snprintf(intrinsics, sizeof(intrinsics),
                "--size 0.38 --fx %.6f --fy %.6f --cx %.6f --cy %.6f", cam.fx, cam.fy, cam.cx,
                cam.cy);
  const CliRun r = run(png_ + " " + intrinsics + " --decimate 1");
  ASSERT_EQ(r.status, 0) << r.out;
  ASSERT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  int id = -1;
  double c[8], t[3], q[4], residual = -1.0;
  ASSERT_EQ(
      std::sscanf(r.out.c_str(),
                  "{\"id\": %d, \"corners\": [[%lf, %lf], [%lf, %lf], [%lf, %lf], [%lf, %lf]], "
                  "\"pose\": {\"t\": [%lf, %lf, %lf], \"q\": [%lf, %lf, %lf, %lf]}, "
                  "\"residual\": %lf}",
                  &id, &c[0], &c[1], &c[2], &c[3], &c[4], &c[5], &c[6], &c[7], &t[0], &t[1], &t[2],
                  &q[0], &q[1], &q[2], &q[3], &residual),
      17)
      << r.out;
  EXPECT_EQ(id, 0);
  // The tag (at the pad centre) in the camera frame, from the ground truth.
  const Eigen::Vector3d truth = toEigen(pMc_).inverse().translation();
  EXPECT_LT((Eigen::Vector3d(t[0], t[1], t[2]) - truth).norm(), 0.02) << r.out;
  EXPECT_NEAR(Eigen::Vector4d(q[0], q[1], q[2], q[3]).norm(), 1.0, 1e-6);
  EXPECT_GE(residual, 0.0);
  EXPECT_LT(residual, 1.0);
  // Corners surround the projected centre.
  const Eigen::Vector2d centre = cam.project(truth);
  EXPECT_NEAR((c[0] + c[2] + c[4] + c[6]) / 4.0, centre.x(), 1.0);
  EXPECT_NEAR((c[1] + c[3] + c[5] + c[7]) / 4.0, centre.y(), 1.0);
}

TEST_F(Cli, CornersOnlyWithoutSizeAndIntrinsics) {
  const CliRun r = run(png_);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out.rfind("{\"id\": 0, \"corners\": [[", 0), 0u) << r.out;
  EXPECT_EQ(r.out.find("pose"), std::string::npos);
}

TEST_F(Cli, FailsClearlyOnBadInput) {
  CliRun r = run(::testing::TempDir() + "no_such_image.png");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("cannot read image"), std::string::npos) << r.out;
  r = run(png_ + " --size 0.38 --fx 300");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("--size needs all of"), std::string::npos) << r.out;
  r = run(png_ + " --size 0.38 --fx 0 --fy 300 --cx 320 --cy 240");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("bad intrinsics"), std::string::npos) << r.out;
  r = run(png_ + " --family tag99h1");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("unknown tag family"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace tag_servo
