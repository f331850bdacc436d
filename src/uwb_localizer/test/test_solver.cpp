// Accuracy of the paper's WLS (eq. 2-7) and of the ML refinement, covariance consistency and
// outlier rejection, on synthetic ranges at the paper scenario's anchors.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>

#include "synthetic_ranges.h"
#include "uwb_localizer/dilution_of_precision.h"
#include "uwb_localizer/localizer.h"

namespace uwb_localizer {
namespace {

using test::paperAnchors;
using test::rangesTo;

Localizer makeLocalizer(SolverMethod method, bool reject = true) {
  LocalizerOptions o;
  o.method = method;
  o.reject_outliers = reject;
  return Localizer(o);
}

TEST(Solver, ParsesMethodNames) {
  SolverMethod m;
  ASSERT_TRUE(parseSolverMethod("paper_wls", &m));
  EXPECT_EQ(m, SolverMethod::kPaperWls);
  ASSERT_TRUE(parseSolverMethod("ml", &m));
  EXPECT_EQ(m, SolverMethod::kMaximumLikelihood);
  EXPECT_FALSE(parseSolverMethod("ML ", &m));
}

TEST(Solver, ExactRangesGiveExactFixWithBothMethods) {
  // Includes heights at and around the anchors' own (0.2-2.5 m), where z is worst conditioned.
  const std::vector<Eigen::Vector3d> tags = {{-8, 6, 4},  {0, 0, 0.3}, {3, -2, 1.3},
                                             {9, 9, 2.0}, {-15, 4, 6}, {25, -30, 10}};
  for (const SolverMethod method : {SolverMethod::kPaperWls, SolverMethod::kMaximumLikelihood}) {
    const Localizer localizer = makeLocalizer(method);
    for (const auto& tag : tags) {
      const Fix fix = localizer.solve(rangesTo(paperAnchors(), tag, 0.1));
      ASSERT_TRUE(fix.ok()) << toString(method) << " " << toString(fix.status);
      EXPECT_LT((fix.position - tag).norm(), 1e-6) << toString(method) << " at " << tag.transpose();
      EXPECT_TRUE(fix.rejected.empty());
      EXPECT_EQ(fix.used.size(), 6u);
      EXPECT_LT(fix.residual_rms, 1e-6);
      EXPECT_EQ(fix.layout, AnchorLayout::kVolume);
    }
  }
}

TEST(Solver, ExactFixIsIndependentOfTheFrameOrigin) {
  // The linearisation is written about the anchors' centroid; far from the origin the normal
  // equations of eq. 7 would otherwise be badly scaled.
  std::vector<Eigen::Vector3d> anchors = paperAnchors();
  const Eigen::Vector3d offset(4.0e5, -3.0e5, 120.0);
  for (auto& a : anchors) a += offset;
  const Eigen::Vector3d tag = offset + Eigen::Vector3d(-8, 6, 4);
  const Fix fix = makeLocalizer(SolverMethod::kPaperWls).solve(rangesTo(anchors, tag, 0.1));
  ASSERT_TRUE(fix.ok());
  EXPECT_LT((fix.position - tag).norm(), 1e-4);
}

// Monte Carlo at the scenario's start point, 4 m up, where the geometry is well conditioned.
struct MonteCarlo {
  double rmse = 0.0;
  Eigen::Vector3d mean_error = Eigen::Vector3d::Zero();
  double mean_mahalanobis2 = 0.0;  // e^T C^-1 e with C the reported covariance
};

MonteCarlo monteCarlo(const Localizer& localizer, const Eigen::Vector3d& tag, int n) {
  std::mt19937 rng(7);
  MonteCarlo mc;
  for (int i = 0; i < n; ++i) {
    const Fix fix = localizer.solve(rangesTo(paperAnchors(), tag, 0.1, &rng));
    EXPECT_TRUE(fix.ok());
    const Eigen::Vector3d e = fix.position - tag;
    mc.rmse += e.squaredNorm();
    mc.mean_error += e;
    mc.mean_mahalanobis2 += e.dot(fix.covariance.ldlt().solve(e));
  }
  mc.rmse = std::sqrt(mc.rmse / n);
  mc.mean_error /= n;
  mc.mean_mahalanobis2 /= n;
  return mc;
}

TEST(Solver, MaximumLikelihoodReachesTheCramerRaoBound) {
  const Eigen::Vector3d tag(2, -3, 4);
  const double bound = std::sqrt(cramerRaoBound(rangesTo(paperAnchors(), tag, 0.1), tag).trace());
  const MonteCarlo ml = monteCarlo(makeLocalizer(SolverMethod::kMaximumLikelihood), tag, 2000);
  const MonteCarlo paper = monteCarlo(makeLocalizer(SolverMethod::kPaperWls, false), tag, 2000);
  EXPECT_GT(ml.rmse / bound, 0.92);
  EXPECT_LT(ml.rmse / bound, 1.05);
  EXPECT_LT(ml.rmse, paper.rmse);
  EXPECT_LT(ml.mean_error.norm(), 0.1 * bound);
  // Reported covariance matches the actual errors: E[e^T C^-1 e] = 3.
  EXPECT_NEAR(ml.mean_mahalanobis2, 3.0, 0.4);
  EXPECT_NEAR(paper.mean_mahalanobis2, 3.0, 0.6);
}

TEST(Solver, HeightPriorRemovesMirrorErrorsAtTheScenarioStart) {
  // At (-8, 6, 4) a mirrored minimum sometimes fits the ranges as well as the true one;
  // with a coarse height (0.1 m off, sigma 0.2 m) the ML fix is efficient again.
  const Eigen::Vector3d tag(-8, 6, 4);
  const double bound = std::sqrt(cramerRaoBound(rangesTo(paperAnchors(), tag, 0.1), tag).trace());
  FixAiding prior;
  prior.height = HeightMeasurement{4.1, 0.2};
  LocalizerOptions no_half_space;
  no_half_space.plane_side = PlaneSide::kEither;
  const Localizer localizer(no_half_space);
  std::mt19937 rng(7);
  double with_sq = 0.0, without_sq = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const auto ranges = rangesTo(paperAnchors(), tag, 0.1, &rng);
    with_sq += (localizer.solve(ranges, prior).position - tag).squaredNorm();
    without_sq += (localizer.solve(ranges).position - tag).squaredNorm();
  }
  EXPECT_LT(std::sqrt(with_sq / 2000) / bound, 1.05);
  EXPECT_LT(with_sq, without_sq);
}

TEST(Solver, OneNlosRangeIsRejectedWhicheverAnchorCarriesIt) {
  const Eigen::Vector3d tag(-8, 6, 4);
  std::mt19937 rng(11);
  for (int biased = 0; biased < 6; ++biased) {
    auto ranges = rangesTo(paperAnchors(), tag, 0.1, &rng);
    ranges[biased].range += 1.5;
    const Fix ml = makeLocalizer(SolverMethod::kMaximumLikelihood).solve(ranges);
    ASSERT_TRUE(ml.ok()) << toString(ml.status);
    ASSERT_EQ(ml.rejected.size(), 1u) << "biased anchor " << biased;
    EXPECT_EQ(ml.rejected[0], biased);
    EXPECT_EQ(ml.used.size(), 5u);
    // Within the accuracy the five remaining anchors allow (z is weak without some of them).
    EXPECT_LT((ml.position - tag).norm(), 4.0 * std::sqrt(ml.covariance.trace()));
    EXPECT_LT((ml.position - tag).head<2>().norm(), 0.3);
    // Without rejection the same range drags the fix by about its bias.
    const Fix dragged = makeLocalizer(SolverMethod::kMaximumLikelihood, false).solve(ranges);
    EXPECT_GT((dragged.position - tag).norm(), (ml.position - tag).norm());
  }
}

TEST(Solver, TwoOutliersAmongSixAreRejected) {
  const Eigen::Vector3d tag(-3, 2, 4.5);
  auto ranges = rangesTo(paperAnchors(), tag, 0.1);
  ranges[1].range += 3.0;  // NLOS
  ranges[4].range -= 2.0;  // a multipath glitch
  const Fix fix = makeLocalizer(SolverMethod::kMaximumLikelihood).solve(ranges);
  ASSERT_TRUE(fix.ok()) << toString(fix.status);
  ASSERT_EQ(fix.rejected.size(), 2u);
  EXPECT_EQ(std::min(fix.rejected[0], fix.rejected[1]), 1);
  EXPECT_EQ(std::max(fix.rejected[0], fix.rejected[1]), 4);
  EXPECT_LT((fix.position - tag).norm(), 1e-6);
}

TEST(Solver, RangesNoPositionExplainsGiveNoFix) {
  // 1 m to every anchor of a 20 m layout: no subset is consistent, so no fix at all.
  auto ranges = rangesTo(paperAnchors(), Eigen::Vector3d(-3, 2, 4.5), 0.1);
  for (auto& r : ranges) r.range = 1.0;
  const Fix fix = makeLocalizer(SolverMethod::kMaximumLikelihood).solve(ranges);
  EXPECT_EQ(fix.status, FixStatus::kInconsistent);
  EXPECT_FALSE(fix.ok());
  EXPECT_EQ(fix.rejected.size(), 2u);  // tried max_outliers removals first
}

TEST(Solver, PaperWlsWithRejectionAlsoDropsTheOutlier) {
  const Eigen::Vector3d tag(-8, 6, 4);
  auto ranges = rangesTo(paperAnchors(), tag, 0.1);
  ranges[3].range += 1.5;
  const Fix fix = makeLocalizer(SolverMethod::kPaperWls).solve(ranges);
  ASSERT_TRUE(fix.ok());
  ASSERT_EQ(fix.rejected.size(), 1u);
  EXPECT_EQ(fix.rejected[0], 3);
  EXPECT_LT((fix.position - tag).norm(), 1e-6);
}

TEST(Solver, Chi2ThresholdMatchesTables) {
  EXPECT_NEAR(chi2Threshold(10, 1.6449), 18.307, 0.2);  // 95 %
  EXPECT_NEAR(chi2Threshold(3, 2.3263), 11.345, 0.3);   // 99 %
  EXPECT_NEAR(chi2Threshold(1, 2.3263), 6.635, 0.4);
}

}  // namespace
}  // namespace uwb_localizer

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
