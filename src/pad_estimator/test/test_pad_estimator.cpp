// PadEstimator: the ordering of the filter's inputs (a tag pose that overtook its velocity
// sample waits for it, boundedly), the estimate it hands on (level frame, the pad's own
// velocity, the height) and the innovation of every measurement.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "pad_estimator/pad_estimator.h"

namespace pad_estimator {
namespace {

using R = TargetFilter::Result;

PositionMeasurement pose(double stamp, const Eigen::Vector3d& p, double std = 0.01) {
  PositionMeasurement m;
  m.stamp = stamp;
  m.position = p;
  m.covariance = Eigen::Matrix3d::Identity() * std * std;
  m.surface_radius = 0.5;  // a 1 m pad
  return m;
}

// The rangefinder's beam, tilted by `tilt` (rad) towards +x.
Eigen::Vector3d beam(double tilt = 0.0) { return {std::sin(tilt), 0.0, -std::cos(tilt)}; }

EstimatorConfig config() {
  EstimatorConfig c;
  c.filter.confirm_window_s = 0.0;  // every start is an estimate at once
  return c;
}

TEST(PadEstimator, APoseThatOvertookItsVelocitySampleWaitsForIt) {
  PadEstimator e(config());
  for (double t = 0.0; t <= 1.0 + 1e-9; t += 0.05) e.addVehicleVelocity(t, Eigen::Vector3d::Zero());
  // Captured at 1.2, arriving at 1.5, before the velocity of 1.2 did.
  e.addTagPose(pose(1.2, {1.0, 0.0, -3.0}), 1.5);
  EXPECT_EQ(e.heldPoses(), 1u);
  EXPECT_TRUE(e.takeReports().empty());
  EXPECT_FALSE(e.estimate(1.5).position_valid);
  e.addVehicleVelocity(1.25, Eigen::Vector3d::Zero());  // brackets 1.2 (gap 0.25 > 0.1: not yet)
  EXPECT_EQ(e.heldPoses(), 1u);
  e.addVehicleVelocity(1.2, Eigen::Vector3d::Zero());  // the sample of the capture
  EXPECT_EQ(e.heldPoses(), 0u);
  const auto reports = e.takeReports();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].result, R::kStarted);
  EXPECT_FALSE(reports[0].innovation.compared);  // nothing to compare a start with
  EXPECT_TRUE(e.estimate(1.5).position_valid);
}

TEST(PadEstimator, AHeldPoseIsFusedAfterTheVelocityWaitWhateverComes) {
  EstimatorConfig c = config();
  c.velocity_wait_s = 0.3;
  PadEstimator e(c);
  e.addVehicleVelocity(0.0, Eigen::Vector3d::Zero());
  e.addTagPose(pose(0.5, {1.0, 0.0, -3.0}), 0.8);  // the velocity stream died at 0
  EXPECT_FALSE(e.estimate(1.09).position_valid);
  EXPECT_EQ(e.heldPoses(), 1u);
  EXPECT_TRUE(e.estimate(1.1).position_valid);
  EXPECT_EQ(e.heldPoses(), 0u);
}

TEST(PadEstimator, WithoutAnyVelocityThePoseIsFusedAtOnce) {
  PadEstimator e(config());
  e.addTagPose(pose(0.5, {1.0, 0.0, -3.0}), 0.8);
  EXPECT_EQ(e.heldPoses(), 0u);
  EXPECT_TRUE(e.estimate(0.8).position_valid);
}

// A vehicle flying east at 1 m/s over a still pad: the estimate is in the level frame,
// the relative velocity is the vehicle's, reversed, and the pad's own velocity is zero.
TEST(PadEstimator, TheEstimateIsThePadRelativeToTheVehicleInTheLevelFrame) {
  PadEstimator e(config());
  const Eigen::Vector3d v(1.0, 0.0, 0.0);
  const Eigen::Vector3d pad(5.0, 1.0, 0.0), start(0.0, 0.0, 3.0);
  const auto relative = [&](double t) { return Eigen::Vector3d(pad - (start + v * t)); };
  const double latency = 0.3;
  double next_pose = 0.0;
  for (double now = 0.0; now <= 3.0 + 1e-9; now += 0.02) {
    e.addVehicleVelocity(now, v);
    if (now >= next_pose + latency - 1e-9) {  // a pose captured `latency` ago arrives
      e.addTagPose(pose(next_pose, relative(next_pose)), now);
      next_pose += 0.1;
    }
  }
  const PadEstimate s = e.estimate(3.0);
  ASSERT_TRUE(s.position_valid);
  EXPECT_TRUE(s.visible);
  EXPECT_EQ(s.source, Source::kTag);
  EXPECT_NEAR(s.age, latency, 0.03);
  EXPECT_LT((s.position - relative(3.0)).norm(), 0.01);  // predicted over the latency
  EXPECT_LT((s.velocity + v).norm(), 0.02);
  EXPECT_LT(s.pad_velocity.norm(), 0.02);
  EXPECT_TRUE(s.height_valid);
  EXPECT_NEAR(s.height, 3.0, 0.01);
  EXPECT_GT(s.height_std, 0.0);
  EXPECT_FALSE(s.acceleration_valid);  // the default filter: constant velocity
  EXPECT_GT(s.covariance(0, 0), 0.0);
}

// Every measurement's innovation is reported: on poses with the noise their covariance
// says, of a pad that moves as the filter's model says (constant velocity; the process
// noise nearly off), the mean NIS is the chi-square's mean, 3, within its 99 % bound; a
// pose 2 m off is gated with a NIS beyond the gate.
TEST(PadEstimator, InnovationsAreReportedAndConsistent) {
  EstimatorConfig c = config();
  c.filter.accel_noise = 1e-4;
  PadEstimator e(c);
  std::mt19937 rng(3);
  const double noise = 0.01;
  std::normal_distribution<double> n(0.0, noise);
  double nis = 0.0;
  int compared = 0;
  for (int k = 0; k < 300; ++k) {
    const double t = 0.1 * k;
    const Eigen::Vector3d truth(1.0 + 0.2 * t, -0.5, -3.0);
    e.addTagPose(pose(t, truth + Eigen::Vector3d(n(rng), n(rng), n(rng)), noise), t);
    for (const MeasurementReport& r : e.takeReports()) {
      EXPECT_EQ(r.source, Source::kTag);
      EXPECT_DOUBLE_EQ(r.innovation.gate, e.filter().gate(PositionMeasurement::kTag));
      if (k < 20 || !r.innovation.compared) continue;  // the start-up transient
      nis += r.innovation.nis;
      ++compared;
    }
  }
  ASSERT_EQ(compared, 280);
  const double mean = nis / compared;
  EXPECT_GT(mean, 3.0 - 2.58 * std::sqrt(6.0 / compared));
  EXPECT_LT(mean, 3.0 + 2.58 * std::sqrt(6.0 / compared));
  e.addTagPose(pose(30.0, {7.0, 1.5, -3.0}, noise), 30.0);
  const auto reports = e.takeReports();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].result, R::kGated);
  ASSERT_TRUE(reports[0].innovation.compared);
  EXPECT_GT(reports[0].innovation.nis, reports[0].innovation.gate);
  EXPECT_NEAR(reports[0].innovation.innovation.x(), 0.0, 0.05);  // 7 - (1 + 0.2 x 30)
  EXPECT_NEAR(reports[0].innovation.innovation.y(), 2.0, 0.05);
}

// Poses that arrive out of capture order give the estimate of the same poses in order.
TEST(PadEstimator, OutOfSequencePosesGiveTheInOrderEstimate) {
  PadEstimator in_order(config()), shuffled(config());
  std::vector<PositionMeasurement> poses;
  for (int k = 0; k < 12; ++k) {
    const double t = 0.1 * k;
    poses.push_back(pose(t, Eigen::Vector3d(1.0 + 0.3 * t + 0.002 * (k % 3), 0.2, -2.0)));
  }
  for (const auto& m : poses) in_order.addTagPose(m, 1.5);
  const int order[] = {0, 1, 3, 2, 4, 6, 5, 7, 9, 8, 11, 10};
  for (int k : order) shuffled.addTagPose(poses[k], 1.5);
  int replayed = 0;
  for (const auto& r : shuffled.takeReports()) replayed += r.result == R::kFused;
  EXPECT_EQ(replayed, 11);  // every late pose fused, none stale
  const PadEstimate a = in_order.estimate(1.5), b = shuffled.estimate(1.5);
  ASSERT_TRUE(a.position_valid && b.position_valid);
  EXPECT_LT((a.position - b.position).norm(), 1e-9);
  EXPECT_LT((a.velocity - b.velocity).norm(), 1e-9);
}

// Blind, the estimate is predicted until prediction_timeout_s after the last pose (a final
// descent below the board's fit height is flown on it), then dropped once.
TEST(PadEstimator, ABlindEstimateIsPredictedUntilThePredictionTimeout) {
  EstimatorConfig c = config();
  c.prediction_timeout_s = 6.0;
  PadEstimator e(c);
  for (int k = 0; k < 10; ++k) e.addTagPose(pose(0.1 * k, {1.0 + 0.03 * k, 0.0, -1.0}), 0.1 * k);
  const PadEstimate late = e.estimate(0.9 + 5.9);
  EXPECT_TRUE(late.position_valid);
  EXPECT_FALSE(late.visible);
  EXPECT_NEAR(late.position.x(), 1.27 + 0.3 * 5.9, 0.05);  // the velocity carried on
  EXPECT_FALSE(e.takeExpired());
  EXPECT_FALSE(e.estimate(0.9 + 6.1).position_valid);
  EXPECT_TRUE(e.takeExpired());
  EXPECT_FALSE(e.takeExpired());
}

// --- UWB fixes and ranges ---------------------------------------------------------------

// A pad driving east at 0.5 m/s, 4 m north-east of a vehicle hovering 3 m above it; its UWB
// relative fix is off by a constant bias and 5 cm of white noise per axis.
struct UwbWorld {
  Eigen::Vector3d bias{0.3, -0.25, 0.2};
  double white = 0.05;
  std::mt19937 rng{11};
  Eigen::Vector3d pad(double t) const { return {4.0 + 0.5 * t, 4.0, 0.0}; }
  Eigen::Vector3d vehicle(double) const { return {0.0, 0.0, 3.0}; }
  Eigen::Vector3d relative(double t) const { return pad(t) - vehicle(t); }
  // One 10 Hz epoch: the vehicle's fix (noise-free) and the pad's (bias and noise), each
  // with half the white variance, or `std` per axis when given.
  void fixes(double t, PadEstimator* e, double std = 0.0) {
    std::normal_distribution<double> n(0.0, white);
    const Eigen::Matrix3d cov =
        Eigen::Matrix3d::Identity() * (std > 0.0 ? std * std : white * white) / 2.0;
    e->addPadFix(t, pad(t) + bias + Eigen::Vector3d(n(rng), n(rng), n(rng)), cov);
    e->addVehicleFix(t, vehicle(t), cov, t);
  }
};

TEST(PadEstimator, UwbFixesAloneGiveAnEstimateOfThePadAndItsVelocity) {
  PadEstimator e(config());
  UwbWorld w;
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.1 * k;
    e.addVehicleVelocity(t, Eigen::Vector3d::Zero());
    w.fixes(t, &e);
  }
  const PadEstimate s = e.estimate(10.0);
  ASSERT_TRUE(s.position_valid);
  EXPECT_EQ(s.source, Source::kUwb);
  EXPECT_FALSE(s.visible);
  EXPECT_TRUE(std::isinf(s.age));
  EXPECT_NEAR(s.uwb_age, 0.0, 1e-9);
  // Where UWB puts the pad (its bias is not observable without a tag), within its noise.
  EXPECT_LT((s.position - (w.relative(10.0) + w.bias)).norm(), 0.1);
  EXPECT_LT((s.pad_velocity - Eigen::Vector3d(0.5, 0.0, 0.0)).norm(), 0.1);
  // ... and as unsure as the bias is (0.5 m per axis).
  EXPECT_GT(std::sqrt(s.covariance(0, 0)), 0.4);
}

// Tag and UWB disagree by the fix's bias: the tag is the estimate, and the bias a state it
// measures, so that a blind prediction is not pulled towards the fixes. Against the same
// fixes fused as unbiased (uwb_bias_std 0) with a covariance that covers the bias (0.5 m),
// which drag the blind estimate towards them.
TEST(PadEstimator, TagPosesMeasureTheUwbBiasAndTheBlindEstimateKeepsToThem) {
  const auto fly = [](double bias_std) {
    EstimatorConfig c = config();
    c.filter.uwb_bias_std = bias_std;
    PadEstimator e(c);
    UwbWorld w;
    std::normal_distribution<double> n(0.0, 0.002);
    std::mt19937 rng(5);
    for (int k = 0; k <= 120; ++k) {  // 12 s: tags for 8 s, then 4 s blind
      const double t = 0.1 * k;
      e.addVehicleVelocity(t, Eigen::Vector3d::Zero());
      w.fixes(t, &e, bias_std > 0.0 ? 0.0 : 0.5);
      if (t <= 8.0 + 1e-9) {
        e.addTagPose(pose(t, w.relative(t) + Eigen::Vector3d(n(rng), n(rng), n(rng)), 0.002), t);
      }
      if (std::abs(t - 8.0) < 1e-9) {
        const PadEstimate seen = e.estimate(t);
        EXPECT_LT((seen.position - w.relative(t)).norm(), 0.01) << "bias std " << bias_std;
      }
    }
    return (e.estimate(12.0).position - w.relative(12.0)).norm();
  };
  const double with_bias = fly(0.5), unbiased = fly(0.0);
  std::printf("blind 4 s: %.3f m off with the bias a state, %.3f m fused as unbiased\n", with_bias,
              unbiased);
  EXPECT_LT(with_bias, 0.1);
  EXPECT_GT(unbiased, 2.0 * with_bias);
}

// Blind for 2 s after the last tag pose (a final descent below the board's fit height),
// over fixes whose noise is 20 cm per axis (UWB near the ground): within uwb_tag_holdoff_s
// the fixes correct their bias only, and the estimate is the tag's prediction (the same as
// without any fix); fused in full (holdoff 0) they pull it by their noise.
TEST(PadEstimator, WithinTheHoldoffUwbFixesDoNotPullABlindEstimate) {
  const auto fly = [](double holdoff, bool uwb) {
    EstimatorConfig c = config();
    c.filter.uwb_tag_holdoff_s = holdoff;
    PadEstimator e(c);
    UwbWorld w;
    w.white = 0.2;
    std::normal_distribution<double> n(0.0, 0.002);
    std::mt19937 rng(9);              // the tags' own: the same poses with and without fixes
    for (int k = 0; k <= 100; ++k) {  // 10 s: tags for 8 s, then 2 s blind
      const double t = 0.1 * k;
      e.addVehicleVelocity(t, Eigen::Vector3d::Zero());
      if (uwb) w.fixes(t, &e);
      if (t <= 8.0 + 1e-9) {
        e.addTagPose(pose(t, w.relative(t) + Eigen::Vector3d(n(rng), n(rng), n(rng)), 0.002), t);
      }
    }
    int held = 0;
    for (const auto& r : e.takeReports()) held += r.result == R::kHeldOff;
    const PadEstimate s = e.estimate(10.0);
    if (uwb) EXPECT_LT(s.uwb_age, 0.11) << "the held-off fixes still say UWB is alive";
    return std::make_pair((s.position - w.relative(10.0)).head<2>().norm(), held);
  };
  const auto tag_only = fly(3.0, false), held = fly(3.0, true), fused = fly(0.0, true);
  std::printf(
      "blind 2 s: %.3f m off with the holdoff (%d fixes held off), %.3f m without it, %.3f m "
      "without fixes\n",
      held.first, held.second, fused.first, tag_only.first);
  EXPECT_EQ(held.second, 100);  // every fix but the first (which started the estimate)
  EXPECT_EQ(fused.second, 0);
  EXPECT_NEAR(held.first, tag_only.first, 0.005);
  EXPECT_GT(fused.first, 2.0 * held.first);
}

// A tag seen 3 m from where UWB puts the pad, frame after frame and consistent with itself
// (a spoof, another tag): gated, and never the estimate while UWB vouches for it.
TEST(PadEstimator, ConsistentTagPosesFarFromUwbNeverTakeTheEstimate) {
  PadEstimator e(config());
  UwbWorld w;
  int gated = 0;
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.1 * k;
    e.addVehicleVelocity(t, Eigen::Vector3d::Zero());
    w.fixes(t, &e);
    if (k >= 20) e.addTagPose(pose(t, w.relative(t) + Eigen::Vector3d(3.0, 0.0, 0.0)), t);
    for (const auto& r : e.takeReports()) {
      if (r.source != Source::kTag) continue;
      EXPECT_NE(r.result, R::kFused);
      EXPECT_NE(r.result, R::kRestarted);
      gated += r.result == R::kGated;
    }
  }
  EXPECT_EQ(gated, 81);
  const PadEstimate s = e.estimate(10.0);
  EXPECT_FALSE(s.visible);
  EXPECT_LT((s.position - (w.relative(10.0) + w.bias)).norm(), 0.15);
}

// Without UWB the same jump, consistent over max_rejections poses, restarts the estimate on
// the tag (the pad was swapped, the vehicle relocalised).
TEST(PadEstimator, WithoutUwbConsistentTagPosesRestartTheEstimate) {
  PadEstimator e(config());
  for (int k = 0; k < 10; ++k) e.addTagPose(pose(0.1 * k, {1.0, 0.0, -3.0}), 0.1 * k);
  bool restarted = false;
  for (int k = 10; k < 20; ++k) {
    e.addTagPose(pose(0.1 * k, {4.0, 0.0, -3.0}), 0.1 * k);
    for (const auto& r : e.takeReports()) restarted |= r.result == R::kRestarted;
  }
  EXPECT_TRUE(restarted);
  EXPECT_NEAR(e.estimate(1.9).position.x(), 4.0, 0.01);
}

// A range corrects the height of an estimate, never starts one.
TEST(PadEstimator, ARangeAloneIsNoEstimate) {
  PadEstimator e(config());
  e.addRange(0.0, 2.0, beam(), 0.0);
  const auto reports = e.takeReports();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].source, Source::kRangefinder);
  EXPECT_EQ(reports[0].result, R::kNoEstimate);
  EXPECT_FALSE(e.estimate(0.0).position_valid);
}

// A blind descent on a vehicle velocity whose vertical part is 5 cm/s off: the ranges keep
// the height where it is; without them it drifts with the integrated error. A tilted beam
// reads the range over cos(tilt).
TEST(PadEstimator, RangesHoldTheHeightOfABlindDescent) {
  const auto descend = [](bool ranges) {
    PadEstimator e(config());
    double height = 2.0;
    const double rate = 0.3, tilt = 0.2;  // m/s down; rad
    for (int k = 0; k <= 400; ++k) {      // 4 s at 100 Hz: a hover seen for 1 s, then 3 s blind
      const double t = 0.01 * k;
      const bool descending = t > 1.0;
      if (descending) height -= rate * 0.01;
      e.addVehicleVelocity(t, Eigen::Vector3d(0.0, 0.0, descending ? -rate + 0.05 : 0.0));
      if (k % 10 == 0 && t <= 1.0) e.addTagPose(pose(t, {0.2, 0.1, -height}, 0.003), t);
      if (ranges && k % 5 == 0) e.addRange(t, height / std::cos(tilt), beam(tilt), t);
    }
    return std::abs(e.estimate(4.0).height - height);
  };
  EXPECT_LT(descend(true), 0.02);
  EXPECT_GT(descend(false), 0.1);  // 3 s x 5 cm/s
}

// The ground beside a pad raised 0.4 m reads 0.4 m more: not the pad (gated), and reported.
TEST(PadEstimator, TheGroundBesideARaisedPadIsGatedAndReportedAsASurfaceDrop) {
  PadEstimator e(config());
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.1 * k;
    e.addTagPose(pose(t, {0.0, 0.0, -1.0}, 0.003), t);
    e.addRange(t + 0.05, 1.0, beam(), t + 0.05);
  }
  EXPECT_NEAR(e.estimate(1.06).surface_drop, 0.0, 0.03);
  e.takeReports();
  e.addRange(1.1, 1.4, beam(), 1.1);
  const auto reports = e.takeReports();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].result, R::kGated);
  const PadEstimate s = e.estimate(1.1);
  EXPECT_NEAR(s.surface_drop, 0.4, 0.03);
  EXPECT_NEAR(s.height, 1.0, 0.03);                       // the estimate kept the pad
  EXPECT_TRUE(std::isnan(e.estimate(1.5).surface_drop));  // older than height_timeout_s
  // The clearance is the newest range whatever it met (here the ground), tilt-corrected.
  EXPECT_NEAR(s.clearance, 1.4, 1e-9);
  e.addRange(1.15, 1.2 / std::cos(0.1), beam(0.1), 1.15);
  EXPECT_NEAR(e.estimate(1.15).clearance, 1.2, 1e-9);
  EXPECT_TRUE(std::isnan(e.estimate(1.6).clearance));  // older than height_timeout_s
}

// A range is the pad's height only where its beam is sure to meet the pad: the point it
// met inside the pad's radius (0.5 m) with the estimate's uncertainty to spare. Beside the
// pad, or tilted past its edge, it measured another surface: not fused (off_pad), and
// reported as the surface's drop.
TEST(PadEstimator, ARangeIsThePadsHeightOnlyWhereItsBeamMeetsThePad) {
  const auto result = [](const Eigen::Vector2d& pad, double range, double tilt) {
    PadEstimator e(config());
    for (int k = 0; k <= 10; ++k) {
      e.addTagPose(pose(0.1 * k, {pad.x(), pad.y(), -3.0}, 0.005), 0.1 * k);
    }
    e.takeReports();
    e.addRange(1.05, range, beam(tilt), 1.05);
    const auto reports = e.takeReports();
    EXPECT_EQ(reports.size(), 1u);
    return std::make_pair(reports.empty() ? R::kInvalid : reports[0].result, e.estimate(1.05));
  };
  EXPECT_EQ(result({0.1, 0.0}, 3.0, 0.0).first, R::kFused);  // over the pad
  const auto beside = result({1.5, 0.0}, 3.6, 0.0);          // the ground, 0.6 m lower
  EXPECT_EQ(beside.first, R::kOffPad);
  EXPECT_NEAR(beside.second.height, 3.0, 0.01);
  EXPECT_NEAR(beside.second.surface_drop, 0.6, 0.01);
  // Over the pad at 0.1 m from its centre, tilted 0.2 rad: the beam meets it 0.71 m aside.
  EXPECT_EQ(result({0.1, 0.0}, 3.0 / std::cos(0.2), 0.2).first, R::kOffPad);
  EXPECT_EQ(result({0.1, 0.0}, 3.0 / std::cos(0.05), 0.05).first, R::kFused);  // 0.05 m aside
  // Poses that do not give the pad's radius: no range is taken for the pad.
  PadEstimator e(config());
  PositionMeasurement p = pose(0.0, {0.0, 0.0, -3.0});
  p.surface_radius = 0.0;
  e.addTagPose(p, 0.0);
  e.addRange(0.05, 3.0, beam(), 0.05);
  EXPECT_EQ(e.takeReports().back().result, R::kOffPad);
}

// A pad 0.6 m high approaches the vehicle, found by UWB first: until the pad is under it,
// the rangefinder reads the ground. Taken for the pad, those ranges put its z 0.6 m low, to
// the rangefinder's centimetre, and the tag poses that followed were gated (random_002 of
// eval-random seed 11 spent its retries on it). Off the pad, they are not fused: every pose
// is, and the height is the tag's, then the range's.
TEST(PadEstimator, TheGroundBeforeTheFirstTagPoseIsNotTakenForThePad) {
  PadEstimator e(config());
  UwbWorld w;
  const double height = 4.0, pad_top = 0.6;  // m over the ground
  const auto relative = [&](double t) {
    return Eigen::Vector3d(1.5 - 0.3 * t, 0.0, pad_top - height);
  };
  std::normal_distribution<double> n(0.0, 0.05);
  int tags = 0, off_pad = 0, ranges_fused = 0;
  for (int k = 0; k <= 100; ++k) {  // 5 s at 20 Hz
    const double t = 0.05 * k;
    e.addVehicleVelocity(t, Eigen::Vector3d::Zero());
    const Eigen::Vector3d r = relative(t);
    if (k % 2 == 0) {  // UWB at 10 Hz, biased
      const Eigen::Matrix3d cov = Eigen::Matrix3d::Identity() * 0.05 * 0.05 / 2.0;
      e.addPadFix(t, r + w.bias + Eigen::Vector3d(n(w.rng), n(w.rng), n(w.rng)), cov);
      e.addVehicleFix(t, Eigen::Vector3d::Zero(), cov, t);
    }
    const bool under = r.head<2>().norm() < 0.5;
    e.addRange(t + 0.01, under ? height - pad_top : height, beam(), t + 0.01);
    if (t >= 2.0 && k % 2 == 0) e.addTagPose(pose(t, r, 0.02), t);
    for (const auto& report : e.takeReports()) {
      if (report.source == Source::kTag) {
        ++tags;
        EXPECT_EQ(report.result, R::kFused) << "tag pose at " << report.stamp;
      }
      if (report.source == Source::kRangefinder) {
        off_pad += report.result == R::kOffPad;
        ranges_fused += report.result == R::kFused;
      }
    }
  }
  EXPECT_EQ(tags, 31);
  EXPECT_GT(off_pad, 60);       // until the pad was under the vehicle (3.33 s)
  EXPECT_GT(ranges_fused, 10);  // then fused: the beam met the pad
  const PadEstimate s = e.estimate(5.0);
  EXPECT_NEAR(s.height, height - pad_top, 0.02);
}

// On an estimate UWB alone holds, one tag pose 1.8 m from it (a tag16h5 false decode; UWB's
// decimetres let it through the gate) is held, not fused: the pad is not "visible" on it
// and the estimate stays UWB's. A second pose that fits it within confirm_window_s
// confirms it, and both are fused.
TEST(PadEstimator, TheFirstTagPoseOnAUwbEstimateWaitsForASecondThatFitsIt) {
  EstimatorConfig c;  // confirm_window_s 0.5 s, reset_timeout_s 2 s
  PadEstimator e(c);
  UwbWorld w;
  const auto fly = [&](double from, double to) {
    for (double t = from; t < to - 1e-9; t += 0.1) {
      e.addVehicleVelocity(t, Eigen::Vector3d::Zero());
      w.fixes(t, &e);
    }
    e.takeReports();
  };
  fly(0.0, 5.0);
  const PadEstimate before = e.estimate(4.9);
  ASSERT_TRUE(before.position_valid);
  e.addVehicleVelocity(4.95, Eigen::Vector3d::Zero());
  e.addTagPose(pose(4.95, w.relative(4.95) + Eigen::Vector3d(1.2, 1.3, 0.0), 0.02), 4.95);
  auto reports = e.takeReports();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].result, R::kUnconfirmed);
  EXPECT_LT(reports[0].innovation.nis, reports[0].innovation.gate);  // UWB's gate passes it
  PadEstimate s = e.estimate(4.95);
  EXPECT_FALSE(s.visible);
  EXPECT_TRUE(std::isinf(s.age));
  EXPECT_LT((s.position - before.position).norm(), 0.1);
  // No second pose fits it (the next is of the pad, 1.8 m away): the pad's pose replaces
  // it as the one awaiting; the pose after that confirms the pad's.
  fly(5.0, 5.5);
  for (double t : {5.5, 5.6}) {
    e.addVehicleVelocity(t, Eigen::Vector3d::Zero());
    e.addTagPose(pose(t, w.relative(t), 0.02), t);
  }
  reports = e.takeReports();
  ASSERT_EQ(reports.size(), 2u);
  EXPECT_EQ(reports[0].result, R::kUnconfirmed);
  EXPECT_EQ(reports[1].result, R::kFused);
  s = e.estimate(5.6);
  EXPECT_TRUE(s.visible);
  EXPECT_LT((s.position - w.relative(5.6)).norm(), 0.05);  // the tag's, not UWB's (bias 0.45 m)
  // Tracked, a tag pose is fused at once.
  e.addVehicleVelocity(5.7, Eigen::Vector3d::Zero());
  e.addTagPose(pose(5.7, w.relative(5.7), 0.02), 5.7);
  EXPECT_EQ(e.takeReports().back().result, R::kFused);
}

// Late tag poses among UWB fixes and ranges (out of sequence): fused at their stamps, the
// later measurements replayed, so the estimate is the in-order one.
TEST(PadEstimator, LateTagPosesAmongOtherSourcesGiveTheInOrderEstimate) {
  struct Event {
    double arrival;
    int kind;  // 0 tag, 1 range, 2 fixes
    double stamp;
  };
  std::vector<Event> events;
  for (int k = 0; k < 30; ++k) {
    events.push_back({0.1 * k + 0.45, 0, 0.1 * k + 0.1});  // tags 0.35 s late
    events.push_back({0.1 * k + 0.05, 1, 0.1 * k + 0.05});
    events.push_back({0.1 * k + 0.02, 2, 0.1 * k + 0.02});
  }
  const auto run = [&](bool by_arrival) {
    std::vector<Event> order = events;
    std::stable_sort(order.begin(), order.end(), [&](const Event& a, const Event& b) {
      return by_arrival ? a.arrival < b.arrival : a.stamp < b.stamp;
    });
    PadEstimator e(config());
    const auto rel = [](double t) { return Eigen::Vector3d(0.1 + 0.03 * t, 0.05, -2.0); };
    for (const Event& ev : order) {
      const Eigen::Matrix3d cov = Eigen::Matrix3d::Identity() * 0.01;
      if (ev.kind == 0) e.addTagPose(pose(ev.stamp, rel(ev.stamp), 0.003), ev.arrival);
      if (ev.kind == 1) e.addRange(ev.stamp, -rel(ev.stamp).z(), beam(), ev.arrival);
      if (ev.kind == 2) {
        e.addPadFix(ev.stamp, rel(ev.stamp) + Eigen::Vector3d(0.2, 0.0, 0.0), cov);
        e.addVehicleFix(ev.stamp, Eigen::Vector3d::Zero(), cov, ev.arrival);
      }
      for (const auto& r : e.takeReports()) {
        EXPECT_NE(r.result, R::kStale);
        EXPECT_NE(r.result, R::kDuplicate);
      }
    }
    return e.estimate(3.3);
  };
  const PadEstimate late = run(true), in_order = run(false);
  ASSERT_TRUE(late.position_valid && in_order.position_valid);
  EXPECT_LT((late.position - in_order.position).norm(), 1e-6);
  EXPECT_LT((late.velocity - in_order.velocity).norm(), 1e-6);
}

TEST(EstimatorConfig, RefusesAPredictionTimeoutBelowTheResetTimeout) {
  EstimatorConfig c;
  EXPECT_EQ(c.invalidReason(), "");
  c.prediction_timeout_s = 1.0;  // reset_timeout_s is 2
  EXPECT_NE(c.invalidReason().find("prediction_timeout"), std::string::npos);
}

}  // namespace
}  // namespace pad_estimator
