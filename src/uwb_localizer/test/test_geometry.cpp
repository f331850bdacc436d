// Degenerate anchor layouts, the coplanar mirror ambiguity and its priors, the nearly coplanar
// paper layout, the CRLB/DOP helpers and the raw range screening.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "synthetic_ranges.h"
#include "uwb_localizer/anchor_geometry.h"
#include "uwb_localizer/dilution_of_precision.h"
#include "uwb_localizer/localizer.h"
#include "uwb_localizer/range_check.h"

namespace uwb_localizer {
namespace {

using test::paperAnchors;
using test::rangesTo;

const std::vector<Eigen::Vector3d> kFloorAnchors = {
    {-10, -10, 0}, {10, -10, 0}, {10, 10, 0}, {-10, 10, 0}, {0, -12, 0}};

TEST(Geometry, ClassifiesLayouts) {
  EXPECT_EQ(analyzeAnchorGeometry(paperAnchors(), 0.05).layout, AnchorLayout::kVolume);
  const AnchorGeometry floor = analyzeAnchorGeometry(kFloorAnchors, 0.05);
  EXPECT_EQ(floor.layout, AnchorLayout::kCoplanar);
  EXPECT_NEAR(floor.axes(2, 2), 1.0, 1e-9);  // normal oriented up
  EXPECT_EQ(analyzeAnchorGeometry({{0, 0, 0}, {1, 1, 1}, {3, 3, 3}, {-2, -2, -2}}, 0.05).layout,
            AnchorLayout::kCollinear);
  EXPECT_EQ(analyzeAnchorGeometry({{1, 2, 3}, {1, 2, 3}}, 0.05).layout, AnchorLayout::kSinglePoint);
  EXPECT_EQ(analyzeAnchorGeometry({}, 0.05).layout, AnchorLayout::kSinglePoint);
  // Within tolerance of a plane counts as coplanar.
  EXPECT_EQ(
      analyzeAnchorGeometry({{-5, -5, 0.01}, {5, -5, -0.01}, {5, 5, 0.01}, {-5, 5, -0.01}}, 0.05)
          .layout,
      AnchorLayout::kCoplanar);
}

TEST(Geometry, TooFewAnchorsGiveNoFix) {
  const Localizer localizer;
  EXPECT_EQ(localizer.solve({}).status, FixStatus::kTooFewAnchors);
  auto two = rangesTo(paperAnchors(), {1, 2, 3}, 0.1);
  two.resize(2);
  EXPECT_EQ(localizer.solve(two).status, FixStatus::kTooFewAnchors);
}

TEST(Geometry, CollinearAnchorsGiveNoFix) {
  const std::vector<Eigen::Vector3d> line = {{0, 0, 1}, {5, 0, 1}, {10, 0, 1}, {-7, 0, 1}};
  const Fix fix = Localizer().solve(rangesTo(line, {2, 3, 4}, 0.1));
  EXPECT_EQ(fix.status, FixStatus::kCollinearAnchors);
}

TEST(Geometry, CoplanarAnchorsTakeTheSideOfTheHeightThenPlaneSideThenLastFix) {
  const Eigen::Vector3d above(2, -3, 3), below(2, -3, -3);
  const auto ranges = rangesTo(kFloorAnchors, above, 0.1);  // identical for `below`
  const Localizer localizer;

  const Fix assumed = localizer.solve(ranges);
  ASSERT_TRUE(assumed.ok());
  EXPECT_EQ(assumed.layout, AnchorLayout::kCoplanar);
  EXPECT_EQ(assumed.side_source, SideSource::kPlaneSide);
  EXPECT_LT((assumed.position - above).norm(), 1e-6);

  // A measured height is part of the likelihood: it decides, even against plane_side and
  // against a last fix on the other side.
  FixAiding height;
  height.height = HeightMeasurement{-3.0, 0.05};  // a height says the tag is below
  height.last_position = above;
  const Fix from_height = localizer.solve(ranges, height);
  ASSERT_TRUE(from_height.ok());
  EXPECT_EQ(from_height.side_source, SideSource::kLikelihood);
  EXPECT_TRUE(from_height.height_used);
  EXPECT_LT((from_height.position - below).norm(), 1e-6);

  // plane_side outranks the last fix in a tie.
  FixAiding last;
  last.last_position = Eigen::Vector3d(1.5, -3, -2.0);
  const Fix against_last = localizer.solve(ranges, last);
  ASSERT_TRUE(against_last.ok());
  EXPECT_EQ(against_last.side_source, SideSource::kPlaneSide);
  EXPECT_LT((against_last.position - above).norm(), 1e-6);

  LocalizerOptions below_side;
  below_side.plane_side = PlaneSide::kBelow;
  const Fix from_below = Localizer(below_side).solve(ranges);
  ASSERT_TRUE(from_below.ok());
  EXPECT_LT((from_below.position - below).norm(), 1e-6);

  LocalizerOptions no_assumption;
  no_assumption.plane_side = PlaneSide::kEither;
  EXPECT_EQ(Localizer(no_assumption).solve(ranges).status, FixStatus::kAmbiguousSide);
  const Fix from_last = Localizer(no_assumption).solve(ranges, last);
  ASSERT_TRUE(from_last.ok());
  EXPECT_EQ(from_last.side_source, SideSource::kLastFix);
  EXPECT_LT((from_last.position - below).norm(), 1e-6);
}

TEST(Geometry, AHeightLeftOutOfTheFitStillNamesTheSide) {
  // Anchors on a ceiling 3 m up, the tag 1.5 m below them, every range 0.3 m long
  // (uncalibrated antenna delays): no point at the measured height fits the ranges, so the
  // consensus drops the height; the two range-only minima (1.2 m and 4.8 m) tie, and
  // plane_side (above) would pick the wrong one. The dropped height still names the side.
  std::vector<Eigen::Vector3d> ceiling;
  for (const auto& a : kFloorAnchors) ceiling.push_back(a + Eigen::Vector3d(0, 0, 3));
  const Eigen::Vector3d tag(2, -3, 1.5);
  auto ranges = rangesTo(ceiling, tag, 0.05);
  for (auto& r : ranges) r.range += 0.3;
  FixAiding height;
  height.height = HeightMeasurement{1.5, 0.03};
  const Fix fix = Localizer().solve(ranges, height);
  ASSERT_TRUE(fix.ok()) << toString(fix.status);
  EXPECT_TRUE(fix.height_rejected);
  EXPECT_EQ(fix.side_source, SideSource::kRejectedHeight);
  EXPECT_LT(fix.position.z(), 3.0);
}

TEST(Geometry, TheLastFixNeverCarriesAWrongSideIntoEpochsThatCanTell) {
  // Nearly coplanar anchors (the paper's), the tag 3 m up, a last fix on the mirror side (a
  // tie decided wrongly once): each later epoch whose ranges tell the sides apart decides
  // for itself, so the wrong side does not stick.
  const Eigen::Vector3d tag(2, -3, 4.5);
  std::mt19937 rng(11);
  LocalizerOptions options;
  options.plane_side = PlaneSide::kEither;
  const Localizer localizer(options);
  FixAiding wrong;
  wrong.last_position = Eigen::Vector3d(2, -3, -2.0);
  int clear = 0;
  for (int i = 0; i < 200; ++i) {
    const Fix fix = localizer.solve(rangesTo(paperAnchors(), tag, 0.1, &rng), wrong);
    ASSERT_TRUE(fix.ok());
    if (fix.side_source == SideSource::kLastFix) continue;
    ++clear;
    EXPECT_GT(fix.position.z(), 2.5) << fix.position.transpose();
  }
  EXPECT_GT(clear, 150);
}

TEST(Geometry, VerticalAnchorPlaneCannotBeResolvedByHeight) {
  // Anchors on a wall x = 0: a height cannot tell x > 0 from x < 0, the last fix can.
  const std::vector<Eigen::Vector3d> wall = {{0, -5, 0}, {0, 5, 0}, {0, 5, 4}, {0, -5, 4}};
  const Eigen::Vector3d tag(3, 1, 2);
  const auto ranges = rangesTo(wall, tag, 0.1);
  FixAiding height;
  height.height = HeightMeasurement{2.0, 0.05};
  EXPECT_EQ(Localizer().solve(ranges, height).status, FixStatus::kAmbiguousSide);
  FixAiding last;
  last.last_position = Eigen::Vector3d(2.5, 1, 2);
  const Fix fix = Localizer().solve(ranges, last);
  ASSERT_TRUE(fix.ok());
  EXPECT_LT((fix.position - tag).norm(), 1e-6);
}

TEST(Geometry, ThreeAnchorsAndAHeightGiveATestedFix) {
  const std::vector<Eigen::Vector3d> three = {{-10, -10, 0.2}, {10, -10, 2.5}, {0, 12, 1.0}};
  const Eigen::Vector3d tag(1, 2, 5);
  FixAiding height;
  height.height = HeightMeasurement{5.0, 0.05};
  const Fix fix = Localizer().solve(rangesTo(three, tag, 0.1), height);
  ASSERT_TRUE(fix.ok()) << toString(fix.status);
  EXPECT_EQ(fix.layout, AnchorLayout::kCoplanar);
  EXPECT_EQ(fix.side_source, SideSource::kLikelihood);
  // Three ranges and a height: one redundant measurement, so the fix is tested.
  EXPECT_EQ(fix.dof, 1);
  EXPECT_TRUE(fix.consistency_tested);
  EXPECT_LT((fix.position - tag).norm(), 1e-6);
}

TEST(Geometry, CoplanarTagInThePlaneStaysFinite) {
  // On the anchors' plane the out-of-plane direction is unobservable: the fix must still be
  // right in-plane and report a huge but finite z variance.
  const Eigen::Vector3d tag(2, -3, 0);
  const Fix fix = Localizer().solve(rangesTo(kFloorAnchors, tag, 0.1));
  ASSERT_TRUE(fix.ok());
  EXPECT_LT((fix.position - tag).head<2>().norm(), 1e-3);
  EXPECT_TRUE(fix.covariance.allFinite());
  EXPECT_GT(fix.covariance(2, 2), 100.0 * fix.covariance(0, 0));
}

TEST(Geometry, NearlyCoplanarPaperAnchorsUseTheHeightForTheMirrorSide) {
  // At 3 m the paper's anchors (z 0.2-2.5 m) leave a second ML minimum mirrored across their
  // mean plane that noise sometimes makes the lower one; a coarse height (0.1 m off, sigma
  // 0.2 m) in the likelihood picks the right one.
  const Eigen::Vector3d tag(2, -3, 3.0);
  std::mt19937 rng(3);
  LocalizerOptions options;
  options.plane_side = PlaneSide::kEither;
  const Localizer localizer(options);
  FixAiding height;
  height.height = HeightMeasurement{3.1, 0.2};
  int mirrored_without = 0, mirrored_with = 0, ambiguous = 0;
  for (int i = 0; i < 1000; ++i) {
    const auto ranges = rangesTo(paperAnchors(), tag, 0.1, &rng);
    const Fix plain = localizer.solve(ranges);
    const Fix prior = localizer.solve(ranges, height);
    ASSERT_TRUE(plain.ok() && prior.ok());
    if (plain.mirror_ambiguous) {
      ++ambiguous;
      EXPECT_EQ(plain.side_source, SideSource::kLowerResidual);
      EXPECT_NE(prior.side_source, SideSource::kLowerResidual);
      // Of the two minima the one nearer the measured height.
      EXPECT_LE(std::abs(prior.position.z() - height.height->z),
                std::abs(plain.position.z() - height.height->z) + 1e-9);
    }
    mirrored_without += plain.position.z() < 1.0;
    mirrored_with += prior.position.z() < 1.0;
  }
  EXPECT_GT(ambiguous, 10);
  EXPECT_LE(mirrored_with, mirrored_without);
}

TEST(Geometry, HeightPriorKeepsNlosFromPullingTheFixIntoTheMirrorBasin) {
  // Along the paper layout's weak z, an NLOS range can move the ML fix into the mirrored
  // basin and fit well there; a height prior keeps the fix on its side, where the residual
  // test and consensus then find the NLOS range.
  const Eigen::Vector3d tag(-8, 6, 4);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  LocalizerOptions options;
  options.plane_side = PlaneSide::kEither;
  const Localizer localizer(options);
  FixAiding height;
  height.height = HeightMeasurement{4.05, 0.1};
  int mirrored_without = 0, mirrored_with = 0;
  for (int i = 0; i < 3000; ++i) {
    auto ranges = rangesTo(paperAnchors(), tag, 0.1, &rng);
    for (auto& r : ranges) {
      if (u(rng) < 0.05) r.range += 1.5;
    }
    const Fix plain = localizer.solve(ranges);
    const Fix prior = localizer.solve(ranges, height);
    mirrored_without += plain.ok() && plain.position.z() < 1.5;
    mirrored_with += prior.ok() && prior.position.z() < 1.5;
  }
  EXPECT_GT(mirrored_without, 30);
  EXPECT_LT(4 * mirrored_with, mirrored_without);
}

TEST(Dop, SymmetricLayoutHasKnownDop) {
  // Six anchors on the axes around the tag: H^T H = 2 I, so (H^T H)^-1 = I / 2.
  const std::vector<Eigen::Vector3d> axes = {{5, 0, 0},  {-5, 0, 0}, {0, 5, 0},
                                             {0, -5, 0}, {0, 0, 5},  {0, 0, -5}};
  const DilutionOfPrecision dop = dilutionOfPrecision(axes, Eigen::Vector3d::Zero());
  EXPECT_NEAR(dop.pdop, std::sqrt(1.5), 1e-12);
  EXPECT_NEAR(dop.hdop, 1.0, 1e-12);
  EXPECT_NEAR(dop.vdop, std::sqrt(0.5), 1e-12);
  const Eigen::Matrix3d crlb =
      cramerRaoBound(rangesTo(axes, Eigen::Vector3d::Zero(), 0.2), Eigen::Vector3d::Zero());
  EXPECT_TRUE(crlb.isApprox(Eigen::Matrix3d::Identity() * 0.02, 1e-12));
}

TEST(Dop, PaperLayoutIsPoorInZNearTheAnchorsHeight) {
  const DilutionOfPrecision low = dilutionOfPrecision(paperAnchors(), {0, 0, 1.3});
  const DilutionOfPrecision high = dilutionOfPrecision(paperAnchors(), {0, 0, 5.0});
  EXPECT_GT(low.vdop, 3.0 * low.hdop);
  EXPECT_GT(low.vdop, 2.0 * high.vdop);
}

TEST(Dop, UnobservableDirectionIsBoundedNotInfinite) {
  const Eigen::Matrix3d c = boundedInverse(Eigen::Vector3d(4, 1, 0).asDiagonal(), 1e6);
  EXPECT_NEAR(c(0, 0), 0.25, 1e-12);
  EXPECT_NEAR(c(2, 2), 1e6, 1e-3);
}

TEST(RangeCheck, NamesEachProblem) {
  EXPECT_EQ(checkRange(5.0, 0.1, 100.0), RangeCheck::kOk);
  EXPECT_EQ(checkRange(5.0, 0.0, 100.0), RangeCheck::kOk);  // 0 = default std
  EXPECT_EQ(checkRange(0.0, 0.1, 100.0), RangeCheck::kOk);
  EXPECT_EQ(checkRange(std::nan(""), 0.1, 100.0), RangeCheck::kNotFinite);
  EXPECT_EQ(checkRange(INFINITY, 0.1, 100.0), RangeCheck::kNotFinite);
  EXPECT_EQ(checkRange(-0.5, 0.1, 100.0), RangeCheck::kNegative);
  EXPECT_EQ(checkRange(150.0, 0.1, 100.0), RangeCheck::kTooLong);
  EXPECT_EQ(checkRange(5.0, -0.1, 100.0), RangeCheck::kBadStd);
  EXPECT_EQ(checkRange(5.0, std::nan(""), 100.0), RangeCheck::kBadStd);
}

// The log flood that was: 10,000 unknown ids in one message became one 457,779-character
// warning. The summary stays short and says how many there were.
TEST(RangeCheck, DroppedRangesSummaryIsBoundedWhateverTheInput) {
  DroppedRanges dropped;
  EXPECT_TRUE(dropped.empty());
  EXPECT_EQ(dropped.summary(), "");
  for (int i = 0; i < 10000; ++i) dropped.add("unknown anchor id", "Z" + std::to_string(i), 12.5);
  dropped.add(toString(RangeCheck::kNotFinite), "A3", std::nan(""));
  EXPECT_EQ(dropped.count(), 10001u);
  EXPECT_EQ(dropped.summary(),
            "10000 unknown anchor id ('Z0' 12.5 m, 'Z1' 12.5 m, 'Z2' 12.5 m, +9997 more); "
            "1 range not finite ('A3' nan m)");
  // Ids of any length or content: cut, non-printable bytes replaced.
  dropped.clear();
  EXPECT_TRUE(dropped.empty());
  const std::string huge(100000, 'x');
  dropped.add("duplicate anchor id", huge, 1.0);
  dropped.add("duplicate anchor id", huge, 1.0);  // the same id is listed once
  dropped.add("unknown anchor id", std::string("a\nb\0c\x7f", 6), 2.0);
  EXPECT_EQ(dropped.summary(),
            "2 duplicate anchor id ('xxxxxxxxxxxxxxxx...' 1 m, +1 more); "
            "1 unknown anchor id ('a?b?c?' 2 m)");
  // Any number of reasons and ids: never longer than the cap.
  dropped.clear();
  std::vector<std::string> reasons;
  for (int i = 0; i < 50; ++i) reasons.push_back(std::string(200, 'r') + std::to_string(i));
  for (int i = 0; i < 5000; ++i) {
    dropped.add(reasons[i % reasons.size()].c_str(), huge + std::to_string(i), -1e300);
  }
  EXPECT_EQ(dropped.count(), 5000u);
  EXPECT_LE(dropped.summary().size(), DroppedRanges::kMaxSummaryLength);
  EXPECT_GT(dropped.summary().size(), 100u);
}

}  // namespace
}  // namespace uwb_localizer

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
