// Random epochs thrown at the solver: any layout, count, magnitude, NaN or negative value.
// Whatever comes in, solve() returns, and a fix it calls ok is finite and self-consistent.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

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
      FixAiding prior;
      if (trial % 3 == 0)
        prior.height = HeightMeasurement{randomValue(rng), std::abs(randomValue(rng))};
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

// fuzz_solver (make fuzz) found this: finite but absurd ranges (1e307 m, sigma 1.8e308 m)
// gave an "ok" paper_wls fix whose residual RMS was infinite (the squares overflowed). Such
// measurements are now invalid input. The fuzzer's epoch, then each bound on its own:
TEST(Fuzz, RegressionAbsurdMagnitudesAreInvalidInput) {
  LocalizerOptions options;
  options.method = SolverMethod::kPaperWls;
  options.reject_outliers = false;
  options.max_outliers = 2;
  options.outlier_threshold_sigma = 6.4959398261663477;
  options.planarity_tolerance = 0.70599678621056761;
  options.plane_side = PlaneSide::kEither;
  options.mirror_ambiguity_chi2 = 11.70960002349184;
  const Localizer localizer(options);
  const auto m = [](double x, double y, double z, double range, double sigma) {
    RangeMeasurement r;
    r.anchor = Eigen::Vector3d(x, y, z);
    r.range = range;
    r.sigma = sigma;
    return r;
  };
  const double kBig = 1.7976931348623157e+308;
  const Eigen::Vector3d a(-498.09283325183253, -835.01634270214299, 129.71149639655414);
  const Eigen::Vector3d b(82.780906461526683, -7.8247820376060656e-60, 476.33075937449416);
  std::vector<RangeMeasurement> epoch = {
      m(-11.462755976228856, 1.9456724459483148, 0.5, 1.2070921841738191e+307, 0.10792308774797153),
      m(a.x(), a.y(), a.z(), 1.2070921841738191e+307, 0.10649237889037722),
      m(a.x(), a.y(), a.z(), kBig, kBig),
      m(a.x(), a.y(), a.z(), kBig, kBig),
      m(a.x(), a.y(), a.z(), kBig, kBig),
      m(a.x(), a.y(), a.z(), kBig, 1.7976931348612154e+308),
      m(b.x(), b.y(), b.z(), 483.52822429433468, 1.2388950154303002e+253),
      m(b.x(), b.y(), b.z(), 1.2901091909011912e+308, 1.2901091909011912e+308)};
  FixAiding prior;
  prior.height = HeightMeasurement{-4.9310878907615159e+307, 0.05};
  const Fix fix = localizer.solve(epoch, prior);
  EXPECT_EQ(fix.status, FixStatus::kInvalidInput);
  EXPECT_FALSE(fix.ok() && !std::isfinite(fix.residual_rms));

  // A good epoch (default options), then one value past each bound.
  const Localizer defaults;
  const std::vector<Eigen::Vector3d> anchors = {{0, 0, 0}, {10, 0, 1}, {0, 10, 2}, {10, 10, 0.5}};
  const Eigen::Vector3d tag(3, 4, 5);
  std::vector<RangeMeasurement> good;
  for (const auto& p : anchors) good.push_back(m(p.x(), p.y(), p.z(), (tag - p).norm(), 0.1));
  ASSERT_TRUE(defaults.solve(good).ok());
  for (int bad = 0; bad < 4; ++bad) {
    std::vector<RangeMeasurement> epoch2 = good;
    if (bad == 0) epoch2[1].anchor.x() = 2 * kMaxCoordinate;
    if (bad == 1) epoch2[1].range = 2 * kMaxCoordinate;
    if (bad == 2) epoch2[1].sigma = 2 * kMaxSigma;
    if (bad == 3) epoch2[1].sigma = 0.5 * kMinSigma;
    EXPECT_EQ(defaults.solve(epoch2).status, FixStatus::kInvalidInput) << "case " << bad;
  }
}

}  // namespace
}  // namespace uwb_localizer

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
