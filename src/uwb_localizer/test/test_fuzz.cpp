// Random epochs thrown at the solver: any layout, count, magnitude, NaN or negative value.
// Whatever comes in, solve() returns, and a fix it calls ok is finite and self-consistent.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "uwb_localizer/localizer.h"

namespace uwb_localizer {
namespace {

double randomValue(std::mt19937& rng) {
  std::uniform_int_distribution<int> kind(0, 9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  switch (kind(rng)) {
    case 0:
      return std::nan("");
    case 1:
      return 0.0;
    case 2:
      return 1e6 * u(rng);
    case 3:
      return 1e-9 * u(rng);
    default:
      return 20.0 * u(rng);
  }
}

TEST(Fuzz, RandomEpochsNeverYieldANonFiniteFix) {
  std::mt19937 rng(1234);
  std::uniform_int_distribution<int> count(0, 9), layout(0, 3);
  std::uniform_real_distribution<double> u(-15.0, 15.0), sigma(0.01, 1.0);
  int ok = 0;
  for (int method = 0; method < 2; ++method) {
    LocalizerOptions options;
    options.method = method ? SolverMethod::kMaximumLikelihood : SolverMethod::kPaperWls;
    const Localizer localizer(options);
    for (int trial = 0; trial < 5000; ++trial) {
      const int n = count(rng);
      const int shape = layout(rng);
      const Eigen::Vector3d tag(u(rng), u(rng), u(rng));
      std::vector<RangeMeasurement> ms(n);
      for (auto& m : ms) {
        // Shapes: general, coplanar, collinear, garbage values.
        m.anchor = Eigen::Vector3d(u(rng), u(rng), u(rng));
        if (shape == 1) m.anchor.z() = 0.5;
        if (shape == 2) m.anchor = Eigen::Vector3d(1, 2, 3) * u(rng);
        m.sigma = trial % 97 == 0 ? 0.0 : sigma(rng);
        m.range = (tag - m.anchor).norm() + 0.1 * u(rng);
        if (shape == 3) {
          m.anchor = Eigen::Vector3d(randomValue(rng), randomValue(rng), randomValue(rng));
          m.range = randomValue(rng);
        }
      }
      SidePrior prior;
      if (trial % 3 == 0) prior.height = randomValue(rng);
      if (trial % 5 == 0) prior.last_position = Eigen::Vector3d(u(rng), u(rng), u(rng));
      const Fix fix = localizer.solve(ms, prior);
      const bool valid_input = std::all_of(ms.begin(), ms.end(), [](const RangeMeasurement& m) {
        return m.anchor.allFinite() && std::isfinite(m.range) && m.sigma > 0.0;
      });
      if (!valid_input) {
        EXPECT_EQ(fix.status, FixStatus::kInvalidInput);
      }
      if (!fix.ok()) continue;
      ++ok;
      ASSERT_TRUE(fix.position.allFinite());
      ASSERT_TRUE(fix.covariance.allFinite());
      EXPECT_TRUE(fix.covariance.isApprox(fix.covariance.transpose(), 1e-6));
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(fix.covariance);
      EXPECT_GE(eig.eigenvalues().minCoeff(), -1e-9 * eig.eigenvalues().maxCoeff());
      EXPECT_GE(fix.used.size(), 3u);
      std::set<int> seen;
      for (int i : fix.used) EXPECT_TRUE(i >= 0 && i < n && seen.insert(i).second);
      for (int i : fix.rejected) EXPECT_TRUE(i >= 0 && i < n && seen.insert(i).second);
      EXPECT_TRUE(std::isfinite(fix.residual_rms));
      EXPECT_TRUE(std::isfinite(fix.dop.pdop));
    }
  }
  EXPECT_GT(ok, 1000);  // the fuzzing also exercised the success path
}

}  // namespace
}  // namespace uwb_localizer

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
