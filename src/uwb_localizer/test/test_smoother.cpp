// The constant-velocity smoother: tracks a moving tag, lowers the noise of still fixes,
// refuses time going backwards and restarts after a gap.
#include <gtest/gtest.h>

#include <random>

#include "uwb_localizer/constant_velocity_smoother.h"

namespace uwb_localizer {
namespace {

TEST(Smoother, ReducesNoiseAndTracksVelocity) {
  SmootherOptions options;
  options.acceleration_std = 0.05;
  ConstantVelocitySmoother smoother(options);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.3);
  const Eigen::Vector3d velocity(0.3, -0.2, 0.0);
  const Eigen::Matrix3d cov = Eigen::Matrix3d::Identity() * 0.09;
  double raw_sq = 0.0, smooth_sq = 0.0;
  int n = 0;
  for (int k = 0; k < 400; ++k) {
    const double t = 0.1 * k;
    const Eigen::Vector3d truth = Eigen::Vector3d(1, 2, 3) + velocity * t;
    const Eigen::Vector3d fix = truth + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    ASSERT_TRUE(smoother.update(t, fix, cov));
    if (k >= 100) {
      raw_sq += (fix - truth).squaredNorm();
      smooth_sq += (smoother.position() - truth).squaredNorm();
      ++n;
    }
  }
  EXPECT_LT(smooth_sq, 0.25 * raw_sq);
  EXPECT_LT((smoother.velocity() - velocity).norm(), 0.15);
  EXPECT_LT(smoother.positionCovariance().trace(), cov.trace());
}

TEST(Smoother, RejectsOutOfOrderTimesAndRestartsAfterAGap) {
  ConstantVelocitySmoother smoother;
  const Eigen::Matrix3d cov = Eigen::Matrix3d::Identity() * 0.01;
  ASSERT_TRUE(smoother.update(1.0, Eigen::Vector3d(0, 0, 1), cov));
  ASSERT_TRUE(smoother.update(1.1, Eigen::Vector3d(0.1, 0, 1), cov));
  const Eigen::Vector3d before = smoother.position();
  EXPECT_FALSE(smoother.update(1.1, Eigen::Vector3d(5, 5, 5), cov));
  EXPECT_FALSE(smoother.update(0.5, Eigen::Vector3d(5, 5, 5), cov));
  EXPECT_TRUE(smoother.position().isApprox(before));
  // A gap longer than reset_timeout (1 s): the new fix is taken as is.
  ASSERT_TRUE(smoother.update(5.0, Eigen::Vector3d(7, 8, 9), cov));
  EXPECT_TRUE(smoother.position().isApprox(Eigen::Vector3d(7, 8, 9)));
  EXPECT_TRUE(smoother.velocity().isZero());
}

}  // namespace
}  // namespace uwb_localizer

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
