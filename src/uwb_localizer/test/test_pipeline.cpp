// FixPipeline, the node's and the replay tool's code path: range biases estimated online,
// the height as a measurement (and dropped when it disagrees), the covariance inflated by
// the residuals. Synthetic epochs with known truth; each test compares against the same
// pipeline with the feature off where that is the claim.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdio>
#include <random>

#include "synthetic_ranges.h"
#include "uwb_localizer/fix_pipeline.h"

namespace uwb_localizer {
namespace {

using test::paperAnchors;

std::vector<Anchor> anchorsOf(const std::vector<Eigen::Vector3d>& positions) {
  std::vector<Anchor> anchors;
  for (size_t i = 0; i < positions.size(); ++i) {
    anchors.push_back(Anchor{"A" + std::to_string(i), positions[i], 0.0});
  }
  return anchors;
}

// Ranges from `tag`, each `biases[i]` too long, with noise `sigma`.
std::vector<RawRange> biasedRanges(const std::vector<Eigen::Vector3d>& anchors,
                                   const Eigen::Vector3d& tag, const std::vector<double>& biases,
                                   double sigma, std::mt19937* rng) {
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<RawRange> out;
  for (size_t i = 0; i < anchors.size(); ++i) {
    out.push_back(RawRange{"A" + std::to_string(i),
                           (tag - anchors[i]).norm() + biases[i] + noise(*rng), 0.0});
  }
  return out;
}

// A lawnmower path 2-4 m up across the paper layout, 10 Hz for `seconds`.
Eigen::Vector3d pathAt(double t) {
  return Eigen::Vector3d(8.0 * std::sin(0.05 * t), 7.0 * std::cos(0.031 * t),
                         3.0 + std::sin(0.2 * t));
}

struct FlightErrors {
  double rmse = 0.0;
  double nees3 = 0.0;  // mean of e^T C^-1 e / 3
};

// A volume of anchors 0-5 m high around a 12 m square: z as well observed as x and y.
std::vector<Eigen::Vector3d> volumeAnchors() {
  return {{-6, -6, 0},  {6, -6, 5},  {6, 6, 0},  {-6, 6, 5},
          {0, -7, 2.5}, {0, 7, 0.5}, {-7, 0, 5}, {7, 0, 2.5}};
}

FlightErrors fly(FixPipeline* pipeline, const std::vector<double>& biases, double sigma,
                 double seconds, bool moving, bool with_height, unsigned seed,
                 double last_seconds = 60.0,
                 const std::vector<Eigen::Vector3d>& anchors = paperAnchors()) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> height_noise(0.0, 0.03);
  double sum_sq = 0.0, nees = 0.0;
  int n = 0;
  for (double t = 0.0; t < seconds; t += 0.1) {
    const Eigen::Vector3d truth = moving ? pathAt(t) : pathAt(0.0);
    if (with_height) pipeline->setHeight(t, HeightMeasurement{truth.z() + height_noise(rng), 0.03});
    const EpochResult r = pipeline->process(t, biasedRanges(anchors, truth, biases, sigma, &rng));
    EXPECT_TRUE(r.published) << toString(r.fix.status) << " at t " << t;
    if (!r.published || t < seconds - last_seconds) continue;
    const Eigen::Vector3d e = r.position - truth;
    sum_sq += e.squaredNorm();
    nees += e.dot(r.covariance.ldlt().solve(e)) / 3.0;
    ++n;
  }
  return FlightErrors{std::sqrt(sum_sq / std::max(n, 1)), nees / std::max(n, 1)};
}

const std::vector<double> kBiases = {0.21, 0.12, 0.30, 0.18, 0.25, 0.15};  // m, all long

TEST(RangeBias, IsLearntOnlineWhileMovingAndTheFixGetsBetter) {
  PipelineOptions options;
  options.estimate_range_bias = true;
  FixPipeline learning(anchorsOf(paperAnchors()), options);
  options.estimate_range_bias = false;
  FixPipeline plain(anchorsOf(paperAnchors()), options);
  const FlightErrors learnt = fly(&learning, kBiases, 0.05, 300.0, true, true, 1);
  const FlightErrors ignored = fly(&plain, kBiases, 0.05, 300.0, true, true, 1);
  for (int i = 0; i < learning.biases().size(); ++i) {
    EXPECT_TRUE(learning.biases().observed(i)) << i;
    // Within 3 sigma of the truth, and the sigma is centimetres.
    EXPECT_NEAR(learning.biases().bias(i), kBiases[i], 3.0 * learning.biases().stddev(i)) << i;
    EXPECT_LT(learning.biases().stddev(i), 0.03) << i;
  }
  EXPECT_LT(learnt.rmse, 0.5 * ignored.rmse) << learnt.rmse << " vs " << ignored.rmse;
  // Consistent: the biases' uncertainty is in the weights, so the covariance covers it.
  EXPECT_GT(learnt.nees3, 0.3);
  EXPECT_LT(learnt.nees3, 2.0);
}

TEST(RangeBias, StandingStillDoesNotObserveEveryAnchor) {
  // One place gives ranges-minus-3 constraints per epoch, the same ones every epoch: the
  // biases along the position's directions stay unknown, and observed() says so.
  PipelineOptions options;
  options.estimate_range_bias = true;
  FixPipeline still(anchorsOf(paperAnchors()), options);
  fly(&still, kBiases, 0.05, 60.0, false, false, 2);
  int unobserved = 0;
  for (int i = 0; i < still.biases().size(); ++i) unobserved += !still.biases().observed(i);
  EXPECT_GE(unobserved, 1);
}

TEST(RangeBias, CalibratedBiasesAreRemovedWithEstimationOff) {
  std::vector<Anchor> anchors = anchorsOf(paperAnchors());
  PipelineOptions options;
  FixPipeline uncalibrated(anchors, options);
  for (size_t i = 0; i < anchors.size(); ++i) anchors[i].bias = kBiases[i];
  FixPipeline calibrated(anchors, options);
  const FlightErrors with = fly(&calibrated, kBiases, 0.05, 30.0, true, true, 3, 30.0);
  const FlightErrors without = fly(&uncalibrated, kBiases, 0.05, 30.0, true, true, 3, 30.0);
  EXPECT_LT(with.rmse, 0.1);
  EXPECT_LT(with.rmse, 0.5 * without.rmse);
}

// The held-back real flights' setting, synthesised: a drone in a motion-capture room with 4
// anchors at 0.6-1.1 m, flying 0.2-2.0 m up through their plane, ranges 0.16-0.35 m long
// (uncalibrated) with 7 cm of noise, and a 3 cm height measurement.
struct RoomFlight {
  int wrong_side = 0;  // fixes on the mirror side where the truth is > 0.3 m off the plane
  int far_from_plane = 0;
  double rmse = 0.0;  // 3-D, m
};

RoomFlight flyTheRoom(bool estimate_bias, unsigned seed) {
  const std::vector<Eigen::Vector3d> room = {
      {-2.5, -2.5, 0.6}, {2.5, -2.5, 1.1}, {2.5, 2.5, 0.8}, {-2.5, 2.5, 0.9}};
  const std::vector<double> biases = {0.16, 0.25, 0.35, 0.20};
  PipelineOptions options;
  options.estimate_range_bias = estimate_bias;
  FixPipeline pipeline(anchorsOf(room), options);
  std::mt19937 rng(seed);
  std::normal_distribution<double> height_noise(0.0, 0.03);
  const double plane_z = 0.85;  // the anchors' mean height; their plane is nearly level
  RoomFlight f;
  double sum_sq = 0.0;
  int n = 0;
  for (double t = 0.0; t < 120.0; t += 0.05) {
    const Eigen::Vector3d truth(1.5 * std::cos(0.3 * t), 1.5 * std::sin(0.3 * t),
                                1.1 + 0.9 * std::sin(0.11 * t));
    pipeline.setHeight(t, HeightMeasurement{truth.z() + height_noise(rng), 0.03});
    const EpochResult r = pipeline.process(t, biasedRanges(room, truth, biases, 0.07, &rng));
    if (!r.published) continue;
    const bool far = std::abs(truth.z() - plane_z) > 0.3;
    f.far_from_plane += far;
    f.wrong_side += far && (r.position.z() - plane_z) * (truth.z() - plane_z) < 0.0;
    sum_sq += (r.position - truth).squaredNorm();
    ++n;
  }
  f.rmse = std::sqrt(sum_sq / std::max(n, 1));
  return f;
}

TEST(Height, NoWrongSideFixAwayFromThePlaneWithBiasedRangesAndAHeight) {
  for (const bool estimate : {false, true}) {
    const RoomFlight f = flyTheRoom(estimate, 12);
    std::printf(
        "room flight, estimate_range_bias %d: 3-D RMSE %.3f m, %d wrong-side of %d fixes "
        "> 0.3 m off the plane\n",
        estimate, f.rmse, f.wrong_side, f.far_from_plane);
    EXPECT_GT(f.far_from_plane, 1000) << estimate;
    EXPECT_EQ(f.wrong_side, 0) << "estimate_range_bias " << estimate;
    if (estimate) EXPECT_LE(f.rmse, 0.35);
  }
}

TEST(Height, MakesTheWeakZOfNearlyCoplanarAnchorsObservable) {
  PipelineOptions options;
  FixPipeline pipeline(anchorsOf(paperAnchors()), options);
  std::mt19937 rng(4);
  const Eigen::Vector3d tag(2, -3, 1.5);  // near the anchors' height: z poorly observed
  const EpochResult plain = pipeline.process(
      0.0, biasedRanges(paperAnchors(), tag, std::vector<double>(6, 0.0), 0.1, &rng));
  pipeline.setHeight(0.1, HeightMeasurement{1.5, 0.03});
  const EpochResult aided = pipeline.process(
      0.1, biasedRanges(paperAnchors(), tag, std::vector<double>(6, 0.0), 0.1, &rng));
  ASSERT_TRUE(plain.published && aided.published);
  EXPECT_TRUE(aided.fix.height_used);
  EXPECT_GT(plain.covariance(2, 2), 0.1 * 0.1);
  EXPECT_LT(aided.covariance(2, 2), 0.03 * 0.03 + 1e-9);
  // A height older than height_timeout is not used.
  const EpochResult stale = pipeline.process(
      1.0, biasedRanges(paperAnchors(), tag, std::vector<double>(6, 0.0), 0.1, &rng));
  EXPECT_FALSE(stale.fix.height_used);
}

TEST(Height, ThatDisagreesWithTheRangesIsDroppedLikeAnOutlier) {
  // A rangefinder over a 0.8 m box instead of the ground: the height reads 0.8 m low. Eight
  // anchors in a volume know better, so the outlier test drops the height, not a range.
  const std::vector<Eigen::Vector3d> volume = volumeAnchors();
  PipelineOptions options;
  options.default_range_std = 0.05;
  FixPipeline pipeline(anchorsOf(volume), options);
  std::mt19937 rng(5);
  const Eigen::Vector3d tag(1, 2, 2.0);
  pipeline.setHeight(0.0, HeightMeasurement{1.2, 0.03});
  const EpochResult r =
      pipeline.process(0.0, biasedRanges(volume, tag, std::vector<double>(8, 0.0), 0.05, &rng));
  ASSERT_TRUE(r.published) << toString(r.fix.status);
  EXPECT_TRUE(r.fix.height_rejected);
  EXPECT_FALSE(r.fix.height_used);
  EXPECT_TRUE(r.fix.rejected.empty());
  EXPECT_LT((r.position - tag).norm(), 0.2);
}

TEST(Noise, TheCovarianceIsInflatedWhenTheRangesAreNoisierThanConfigured) {
  // Configured 0.05 m, real 0.15 m: without the residuals' factor the covariance would be
  // 9 times too small in variance. (Without the outlier test: with it, a sigma 3 times too
  // small rejects the largest residuals, and the factor sees only what is left.)
  PipelineOptions options;
  options.default_range_std = 0.05;
  options.localizer.reject_outliers = false;
  FixPipeline adapted(anchorsOf(volumeAnchors()), options);
  options.adapt_range_noise = false;
  FixPipeline fixed(anchorsOf(volumeAnchors()), options);
  const std::vector<double> none(8, 0.0);
  const FlightErrors a = fly(&adapted, none, 0.15, 60.0, true, false, 6, 30.0, volumeAnchors());
  const FlightErrors f = fly(&fixed, none, 0.15, 60.0, true, false, 6, 30.0, volumeAnchors());
  EXPECT_NEAR(adapted.noiseFactor(), 9.0, 2.0);
  EXPECT_GT(f.nees3, 5.0);
  EXPECT_LT(a.nees3, 2.0);
  EXPECT_GT(a.nees3, 0.5);
}

TEST(Noise, QuieterRangesNeverShrinkTheCovarianceBelowTheConfiguredSigma) {
  PipelineOptions options;
  FixPipeline pipeline(anchorsOf(paperAnchors()), options);  // configured 0.10 m
  fly(&pipeline, std::vector<double>(6, 0.0), 0.02, 30.0, true, false, 7, 30.0);
  EXPECT_DOUBLE_EQ(pipeline.noiseFactor(), 1.0);
}

TEST(Pipeline, ScreensBadRangesAndResetForgetsTheTimeline) {
  PipelineOptions options;
  options.estimate_range_bias = true;
  FixPipeline pipeline(anchorsOf(paperAnchors()), options);
  std::mt19937 rng(8);
  std::vector<RawRange> ranges =
      biasedRanges(paperAnchors(), pathAt(0.0), std::vector<double>(6, 0.0), 0.05, &rng);
  ranges.push_back(RawRange{"Z9", 3.0, 0.0});           // unknown anchor
  ranges.push_back(RawRange{"A0", std::nan(""), 0.0});  // duplicate, and NaN
  const EpochResult r = pipeline.process(0.0, ranges);
  EXPECT_EQ(r.dropped.count(), 3u);  // Z9 and both copies of A0
  EXPECT_EQ(r.usable, 5u);
  EXPECT_TRUE(r.published);
  fly(&pipeline, kBiases, 0.05, 100.0, true, true, 9);
  EXPECT_TRUE(pipeline.biases().observed(0));
  pipeline.reset();
  EXPECT_FALSE(pipeline.biases().observed(0));
  EXPECT_DOUBLE_EQ(pipeline.biases().bias(0), 0.0);
}

}  // namespace
}  // namespace uwb_localizer

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
