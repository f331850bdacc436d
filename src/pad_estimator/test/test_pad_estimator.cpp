// PadEstimator: the ordering of the filter's inputs (a tag pose that overtook its velocity
// sample waits for it, boundedly), the estimate it hands on (level frame, the pad's own
// velocity, the height) and the innovation of every measurement.
#include <gtest/gtest.h>

#include <cmath>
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
  return m;
}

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
      EXPECT_DOUBLE_EQ(r.gate, e.filter().gate());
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
  EXPECT_GT(reports[0].innovation.nis, reports[0].gate);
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

TEST(EstimatorConfig, RefusesAPredictionTimeoutBelowTheResetTimeout) {
  EstimatorConfig c;
  EXPECT_EQ(c.invalidReason(), "");
  c.prediction_timeout_s = 1.0;  // reset_timeout_s is 2
  EXPECT_NE(c.invalidReason().find("prediction_timeout"), std::string::npos);
}

}  // namespace
}  // namespace pad_estimator
