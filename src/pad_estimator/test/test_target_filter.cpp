// The latency-compensating Kalman filter (paper eq. 11-19) on synthetic streams.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "filter_test_stream.h"
#include "pad_estimator/target_filter.h"

namespace pad_estimator {
namespace {

// Pad relative to a hovering vehicle: starts at (1, -0.5, -3), moves at 0.3 m/s along x.
Eigen::Vector3d padAt(double t) { return {1.0 + 0.3 * t, -0.5, -3.0}; }

TEST(TargetFilter, ConvergesOnConstantVelocityTarget) {
  TargetFilter filter{FilterConfig()};
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 0.02);
  double sum_v = 0.0, sq_v = 0.0, sq_p = 0.0;
  int n = 0;
  for (int k = 0; k <= 120; ++k) {  // 15 s at 8 Hz
    const double t = k * 0.125;
    const Eigen::Vector3d p = padAt(t) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    const auto r = filter.addMeasurement(measure(t, p));
    EXPECT_TRUE(r == TargetFilter::Result::kFused || r == TargetFilter::Result::kStarted)
        << TargetFilter::name(r);
    FilterState s;
    ASSERT_TRUE(filter.predict(t, &s));
    if (t >= 5.0) {  // after convergence: unbiased, and better than one measurement
      sum_v += s.x(3);
      sq_v += (s.x.segment<2>(3) - Eigen::Vector2d(0.3, 0.0)).squaredNorm();
      sq_p += (s.x.head<3>() - padAt(t)).squaredNorm();
      ++n;
    }
  }
  EXPECT_NEAR(sum_v / n, 0.3, 0.02);
  EXPECT_LT(std::sqrt(sq_v / n), 0.08);
  EXPECT_LT(std::sqrt(sq_p / n), 0.02 * std::sqrt(3.0));  // below the raw measurement noise
  FilterState s;
  ASSERT_TRUE(filter.predict(15.0, &s));
  EXPECT_LT(s.P(0, 0), 0.02 * 0.02);
}

TEST(TargetFilter, CompensatesLatencyBetterThanTheLatestMeasurement) {
  // Paper setting: 8 Hz vision, 0.37 s latency, pad at 0.3 m/s.
  TargetFilter filter{FilterConfig()};
  std::mt19937 rng(2);
  std::normal_distribution<double> noise(0.0, 0.02);
  double sq_filter = 0.0, sq_raw = 0.0;
  int n = 0;
  Eigen::Vector3d latest = Eigen::Vector3d::Zero();
  for (int step = 0; step <= 400; ++step) {  // 40 Hz output clock
    const double now = step * 0.025;
    // Images captured every 0.125 s arrive 0.37 s later.
    for (int k = 0; k * 0.125 + 0.37 <= now + 1e-9; ++k) {
      const double capture = k * 0.125;
      if (capture + 0.37 > now - 0.025 + 1e-9) {
        latest = padAt(capture) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
        filter.addMeasurement(measure(capture, latest));
      }
    }
    FilterState s;
    if (now > 4.0 && filter.predict(now, &s)) {
      sq_filter += (s.x.head<2>() - padAt(now).head<2>()).squaredNorm();
      sq_raw += (latest.head<2>() - padAt(now).head<2>()).squaredNorm();
      ++n;
    }
  }
  ASSERT_GT(n, 100);
  const double rms_filter = std::sqrt(sq_filter / n), rms_raw = std::sqrt(sq_raw / n);
  EXPECT_GT(rms_raw, 0.10);  // 0.3 m/s * (0.37 s + up to 0.125 s)
  EXPECT_LT(rms_filter, 0.04);
  EXPECT_LT(rms_filter * 3.0, rms_raw);
}

// A pad turning on a 10 m circle at 1.5 m/s (8 Hz vision, 0.37 s latency, 5 mm noise,
// the heading measured with 0.01 rad noise), after 6 s: RMS horizontal error of the
// latency-compensated prediction, of the pad's acceleration (v^2 / r = 0.225 m/s^2 to
// the centre), and of the yaw rate (0.15 rad/s).
struct CircleErrors {
  double position = 0.0, acceleration = 0.0, yaw_rate = 0.0;
};
CircleErrors circleRun(const FilterConfig& config) {
  TargetFilter filter{config};
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0.0, 0.005), heading_noise(0.0, 0.01);
  const double w = 1.5 / 10.0;
  const auto pad = [w](double t) {
    return Eigen::Vector3d(10.0 * std::sin(w * t), 10.0 * (1.0 - std::cos(w * t)), -2.0);
  };
  const auto acceleration = [w](double t) {
    return Eigen::Vector2d(-1.5 * w * std::sin(w * t), 1.5 * w * std::cos(w * t));
  };
  double sq = 0.0, sq_a = 0.0, sq_w = 0.0;
  int n = 0, next = 0;
  for (int step = 0; step <= 600; ++step) {  // 40 Hz output clock, 15 s
    const double now = step * 0.025;
    for (; next * 0.125 + 0.37 <= now + 1e-9; ++next) {
      const double t = next * 0.125;
      const Eigen::Vector3d p = pad(t) + Eigen::Vector3d(noise(rng), noise(rng), 0.0);
      PositionMeasurement m = measure(t, p, 0.005);
      m.has_yaw = true;  // the pad heads along its velocity; yaw = w t, wrapped
      m.yaw = std::remainder(w * t + heading_noise(rng), 2.0 * M_PI);
      m.yaw_variance = 0.01 * 0.01;
      filter.addMeasurement(m);
    }
    FilterState s;
    if (now > 6.0 && filter.predict(now, &s)) {
      sq += (s.x.head<2>() - pad(now).head<2>()).squaredNorm();
      sq_a += (filter.padAcceleration(s).head<2>() - acceleration(now)).squaredNorm();
      sq_w += std::pow(s.x(kYawRate) - w, 2);
      ++n;
    }
  }
  EXPECT_GT(n, 300);
  const double k = 1.0 / std::max(n, 1);
  return {std::sqrt(sq * k), std::sqrt(sq_a * k), std::sqrt(sq_w * k)};
}

FilterConfig sitlSinger() {
  FilterConfig singer;  // the SITL configuration (launch/config/sitl/tag_servo.yaml)
  singer.pad_accel_std = 0.2;
  singer.pad_accel_tau_s = 5.0;
  singer.accel_noise = 0.05;
  return singer;
}

TEST(TargetFilter, PadAccelerationStateFollowsATurningPad) {
  FilterConfig constant_velocity;
  const double cv = circleRun(constant_velocity).position;
  const double ca = circleRun(sitlSinger()).position;
  // The constant-velocity prediction misses about 1/2 a L^2 = 1.5-3 cm of the turn.
  EXPECT_GT(cv, 0.012);
  EXPECT_LT(ca, 0.7 * cv);
}

TEST(TargetFilter, MeasuredHeadingGivesTheTurnsAccelerationWithoutTheSingerLag) {
  const CircleErrors singer = circleRun(sitlSinger());
  FilterConfig turning = sitlSinger();  // + the SITL heading states
  turning.pad_yaw_rate_std = 0.3;
  turning.pad_yaw_rate_tau_s = 20.0;
  const CircleErrors turn = circleRun(turning);
  FilterConfig car = turning;  // a pad that only turns: no Singer state
  car.pad_accel_std = 0.0;
  const CircleErrors turn_only = circleRun(car);
  // The Singer state learns the centripetal acceleration over its correlation time and
  // trails it round the circle (its RMS error is about a quarter of the 0.225 m/s^2);
  // the turn is measured and yaw_rate x v is its acceleration. The yaw rate is good to
  // the 0.01 rad heading noise differentiated over the ~1 s the rate noise allows.
  EXPECT_LT(turn.yaw_rate, 0.2 * 0.15);
  EXPECT_LT(turn.acceleration, 0.8 * singer.acceleration)
      << turn.acceleration << " vs " << singer.acceleration;
  EXPECT_LE(turn.position, singer.position) << turn.position << " vs " << singer.position;
  // Without the Singer state's own noise the turn is all there is.
  EXPECT_LT(turn_only.acceleration, 0.6 * singer.acceleration)
      << turn_only.acceleration << " vs " << singer.acceleration;
  EXPECT_LT(turn_only.position, 0.8 * singer.position)
      << turn_only.position << " vs " << singer.position;
}

TEST(TargetFilter, VehicleVelocityChangeIsTheControlInput) {
  // Eq. 13: the pad is static; the vehicle accelerates to 1 m/s east. The relative
  // velocity must become -1 m/s and the relative position follow, without measurements.
  TargetFilter filter{FilterConfig()};
  filter.addVehicleVelocity(0.0, Eigen::Vector3d::Zero());
  for (int k = 0; k < 20; ++k) filter.addMeasurement(measure(k * 0.1, {2.0, 0.0, -3.0}, 0.01));
  filter.addVehicleVelocity(2.0, Eigen::Vector3d::Zero());
  filter.addVehicleVelocity(2.5, Eigen::Vector3d(1.0, 0.0, 0.0));  // linear ramp
  filter.addVehicleVelocity(4.0, Eigen::Vector3d(1.0, 0.0, 0.0));
  FilterState s;
  ASSERT_TRUE(filter.predict(4.0, &s));
  // Vehicle displacement: 0.25 m during the ramp + 1.5 m after it.
  EXPECT_NEAR(s.x(0), 2.0 - 1.75, 0.02);
  EXPECT_NEAR(s.x(3), -1.0, 0.02);
}

TEST(TargetFilter, PadVelocityCancelsTheVehicleVelocitysNoise) {
  // The vehicle hovers at the origin but its velocity sensor (50 Hz) is noisy; the pad
  // drives east at 0.5 m/s, seen at 15 Hz. The relative velocity follows every noisy
  // sample (eq. 13); padVelocity() adds the same sample back, so the noise cancels, where
  // the relative velocity plus the next sample (what a consumer with its own copy of
  // the velocity stream gets) carries it twice.
  TargetFilter filter{FilterConfig()};
  std::mt19937 rng(7);
  std::normal_distribution<double> sensor(0.0, 0.05), camera(0.0, 0.01);
  double sq_own = 0.0, sq_other = 0.0;
  int n = 0;
  for (int k = 0; k <= 500; ++k) {  // 10 s
    const double t = k * 0.02;
    const Eigen::Vector3d noise(sensor(rng), sensor(rng), 0.0);
    filter.addVehicleVelocity(t, noise);
    if (k % 3 == 0) {
      const Eigen::Vector3d pad(1.0 + 0.5 * t, 0.0, -2.0);
      filter.addMeasurement(measure(t, pad + Eigen::Vector3d(camera(rng), camera(rng), 0.0), 0.01));
    }
    FilterState s;
    if (t < 5.0 || !filter.predict(t, &s)) continue;
    const Eigen::Vector3d next(sensor(rng), sensor(rng), 0.0);  // another sample, same noise
    sq_own += (filter.padVelocity(s).head<2>() - Eigen::Vector2d(0.5, 0.0)).squaredNorm();
    sq_other += (s.x.segment<2>(3) + next.head<2>() - Eigen::Vector2d(0.5, 0.0)).squaredNorm();
    ++n;
  }
  ASSERT_GT(n, 200);
  const double own = std::sqrt(sq_own / n), other = std::sqrt(sq_other / n);
  EXPECT_LT(own, 0.5 * other) << own << " vs " << other;
  EXPECT_LT(own, 0.05);  // below one sample's noise (0.07 m/s over two axes)
}

TEST(TargetFilter, GatesOutliersAndRestartsWhenTheyPersist) {
  FilterConfig config;
  config.max_rejections = 3;
  TargetFilter filter{config};
  for (int k = 0; k < 16; ++k) filter.addMeasurement(measure(k * 0.125, padAt(k * 0.125)));
  FilterState before;
  ASSERT_TRUE(filter.predict(2.0, &before));
  EXPECT_EQ(filter.addMeasurement(measure(2.0, padAt(2.0) + Eigen::Vector3d(1.5, 0, 0))),
            TargetFilter::Result::kGated);
  FilterState after;
  ASSERT_TRUE(filter.predict(2.0, &after));
  EXPECT_LT((after.x - before.x).norm(), 1e-9);
  EXPECT_EQ(filter.addMeasurement(measure(2.125, padAt(2.125))), TargetFilter::Result::kFused);
  // A persistent jump (another pad, a relocalised vehicle): restart on it.
  const Eigen::Vector3d jump(3.0, 0.0, 0.0);
  EXPECT_EQ(filter.addMeasurement(measure(2.25, padAt(2.25) + jump)), TargetFilter::Result::kGated);
  EXPECT_EQ(filter.addMeasurement(measure(2.375, padAt(2.375) + jump)),
            TargetFilter::Result::kGated);
  EXPECT_EQ(filter.addMeasurement(measure(2.5, padAt(2.5) + jump)),
            TargetFilter::Result::kRestarted);
  ASSERT_TRUE(filter.predict(2.5, &after));
  EXPECT_NEAR(after.x(0), padAt(2.5).x() + 3.0, 0.005);  // the three jumped ones, fused
}

// A start is confirmed by a second detection that fits it within confirm_window_s. A false
// one (random_002 of `make eval-random SEED=11`: a tag16h5 texture decoded as a board tag
// 2 m from the pad) is replaced by the next true detection instead of being tracked, and
// a start too old to be confirmed (a true detection 1.5 s after the false one) too.
TEST(TargetFilter, AStartIsConfirmedByASecondDetectionThatFitsIt) {
  FilterConfig config;  // confirm_window_s 0.5
  TargetFilter filter{config};
  const Eigen::Vector3d off(2.0, 0.5, 0.0);
  EXPECT_EQ(filter.addMeasurement(measure(0.0, padAt(0.0) + off)), TargetFilter::Result::kStarted);
  EXPECT_TRUE(filter.initialised());
  EXPECT_FALSE(filter.confirmed());
  // The pad itself: the false start does not fit it, so it starts over.
  EXPECT_EQ(filter.addMeasurement(measure(0.1, padAt(0.1))), TargetFilter::Result::kStarted);
  EXPECT_FALSE(filter.confirmed());
  EXPECT_EQ(filter.addMeasurement(measure(0.2, padAt(0.2))), TargetFilter::Result::kFused);
  EXPECT_TRUE(filter.confirmed());
  FilterState s;
  ASSERT_TRUE(filter.predict(0.2, &s));
  EXPECT_LT((s.x.head<3>() - padAt(0.2)).norm(), 0.01);
  // Once confirmed, a false detection is gated as before and the estimate stays.
  EXPECT_EQ(filter.addMeasurement(measure(0.3, padAt(0.3) + off)), TargetFilter::Result::kGated);
  EXPECT_TRUE(filter.confirmed());

  // A start with no second detection within the window: the next one starts over, even
  // where it fits (1.5 s of relative motion at 1 m/s covers 1.5 m of gate).
  TargetFilter late{config};
  EXPECT_EQ(late.addMeasurement(measure(0.0, padAt(0.0) + off)), TargetFilter::Result::kStarted);
  EXPECT_EQ(late.addMeasurement(measure(1.5, padAt(1.5))), TargetFilter::Result::kStarted);
  EXPECT_FALSE(late.confirmed());
  ASSERT_TRUE(late.predict(1.5, &s));
  EXPECT_LT((s.x.head<3>() - padAt(1.5)).norm(), 1e-9);  // the true one, not a blend
  EXPECT_LT(s.x.segment<3>(3).norm(), 1e-9);             // and no velocity made of the jump

  // confirm_window_s 0: the first detection is the estimate at once (as before).
  config.confirm_window_s = 0.0;
  TargetFilter at_once{config};
  EXPECT_EQ(at_once.addMeasurement(measure(0.0, padAt(0.0))), TargetFilter::Result::kStarted);
  EXPECT_TRUE(at_once.confirmed());
  config.confirm_window_s = 2.0 * config.history_s;
  EXPECT_NE(config.invalidReason(), "");
}

// False detections (a decoded ground texture, a board tag taken for another) put the pad
// anywhere: however many of them come in a row, they must not replace the estimate.
TEST(TargetFilter, ScatteredOutliersInARowDoNotRestartIt) {
  FilterConfig config;
  config.max_rejections = 3;
  TargetFilter filter{config};
  for (int k = 0; k < 16; ++k) filter.addMeasurement(measure(k * 0.125, padAt(k * 0.125)));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> anywhere(-2.0, 2.0);
  int k = 16;
  for (int n = 0; n < 12; ++n, ++k) {  // 1.5 s of nothing but outliers, each >= 0.5 m off
    const double t = k * 0.125;
    Eigen::Vector3d off(anywhere(rng), anywhere(rng), 0.5 * anywhere(rng));
    if (off.norm() < 0.5) off *= 0.5 / off.norm();
    // Successive ones at least 0.5 m apart too: what a consistent jump would not do.
    EXPECT_EQ(filter.addMeasurement(measure(t, padAt(t) + off + Eigen::Vector3d(0, 0, n % 2))),
              TargetFilter::Result::kGated)
        << "outlier " << n;
  }
  const double t = k * 0.125;
  EXPECT_EQ(filter.addMeasurement(measure(t, padAt(t))), TargetFilter::Result::kFused);
  FilterState s;
  ASSERT_TRUE(filter.predict(t, &s));
  EXPECT_LT((s.x.head<3>() - padAt(t)).norm(), 0.05);
}

TEST(TargetFilter, OutOfOrderMeasurementsGiveTheInOrderResult) {
  std::vector<PositionMeasurement> ms;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.02);
  for (int k = 0; k < 40; ++k) {
    const double t = k * 0.125;
    ms.push_back(measure(t, padAt(t) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng))));
  }
  TargetFilter in_order{FilterConfig()}, shuffled{FilterConfig()};
  for (const auto& m : ms) in_order.addMeasurement(m);
  // Swap neighbours (after the first): each arrives one frame late.
  std::vector<PositionMeasurement> late = ms;
  for (std::size_t k = 1; k + 1 < late.size(); k += 2) std::swap(late[k], late[k + 1]);
  for (const auto& m : late) {
    const auto r = shuffled.addMeasurement(m);
    EXPECT_TRUE(r == TargetFilter::Result::kFused || r == TargetFilter::Result::kStarted);
  }
  FilterState a, b;
  ASSERT_TRUE(in_order.predict(5.5, &a));
  ASSERT_TRUE(shuffled.predict(5.5, &b));
  EXPECT_LT((a.x - b.x).norm(), 1e-9);
  EXPECT_LT((a.P - b.P).norm(), 1e-12);
}

TEST(TargetFilter, RejectsStaleDuplicateAndInvalidMeasurements) {
  TargetFilter filter{FilterConfig()};  // history_s = 1.5
  for (int k = 0; k <= 24; ++k) filter.addMeasurement(measure(k * 0.125, padAt(k * 0.125)));
  EXPECT_EQ(filter.addMeasurement(measure(1.0, padAt(1.0))), TargetFilter::Result::kStale);
  EXPECT_EQ(filter.addMeasurement(measure(2.5, padAt(2.5))), TargetFilter::Result::kDuplicate);
  PositionMeasurement nan = measure(3.1, padAt(3.1));
  nan.position.x() = std::nan("");
  EXPECT_EQ(filter.addMeasurement(nan), TargetFilter::Result::kInvalid);
  PositionMeasurement zero_cov = measure(3.1, padAt(3.1));
  zero_cov.covariance.setZero();
  EXPECT_EQ(filter.addMeasurement(zero_cov), TargetFilter::Result::kInvalid);
  EXPECT_EQ(filter.addMeasurement(measure(3.1, padAt(3.1))), TargetFilter::Result::kFused);
}

PositionMeasurement withYaw(PositionMeasurement m, double yaw, double sigma = 0.01) {
  m.has_yaw = true;
  m.yaw = yaw;
  m.yaw_variance = sigma * sigma;
  return m;
}

FilterConfig headingConfig() {
  FilterConfig c;
  c.pad_yaw_rate_std = 0.3;
  c.pad_yaw_rate_tau_s = 20.0;
  return c;
}

TEST(TargetFilter, InvalidHeadingIsRefused) {
  TargetFilter filter{headingConfig()};
  EXPECT_EQ(filter.addMeasurement(withYaw(measure(0.0, padAt(0.0)), std::nan(""))),
            TargetFilter::Result::kInvalid);
  EXPECT_EQ(filter.addMeasurement(withYaw(measure(0.0, padAt(0.0)), 0.1, 0.0)),
            TargetFilter::Result::kInvalid);
  EXPECT_EQ(filter.addMeasurement(withYaw(measure(0.0, padAt(0.0)), 0.1, 1e4)),
            TargetFilter::Result::kInvalid);
  EXPECT_FALSE(filter.initialised());
  EXPECT_EQ(filter.addMeasurement(withYaw(measure(0.0, padAt(0.0)), 0.1)),
            TargetFilter::Result::kStarted);
}

TEST(TargetFilter, WithoutYawRateStdHeadingsChangeNothing) {
  // The paper's filter (pad_yaw_rate_std 0) ignores measured headings: bit for bit the
  // same estimate as without them, and no heading reported.
  TargetFilter plain{FilterConfig()}, headed{FilterConfig()};
  for (int k = 0; k <= 40; ++k) {
    const double t = k * 0.125;
    plain.addMeasurement(measure(t, padAt(t)));
    headed.addMeasurement(withYaw(measure(t, padAt(t)), 0.3 * t));
  }
  FilterState a, b;
  ASSERT_TRUE(plain.predict(5.5, &a));
  ASSERT_TRUE(headed.predict(5.5, &b));
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.P, b.P);
  EXPECT_FALSE(b.heading_observed);
  EXPECT_FALSE(headed.estimatesHeading());
  EXPECT_EQ(headed.padAcceleration(b), Eigen::Vector3d::Zero());
}

TEST(TargetFilter, HeadingWrapsThroughPiWithoutAJump) {
  // A pad turning on the spot at 0.5 rad/s through +-pi: the measured heading jumps from
  // +pi to -pi, the estimated rate must not.
  TargetFilter filter{headingConfig()};
  double worst = 0.0;
  for (int k = 0; k <= 160; ++k) {  // 20 s: more than a full turn
    const double t = k * 0.125;
    filter.addMeasurement(withYaw(measure(t, padAt(0.0)), std::remainder(2.5 + 0.5 * t, 2 * M_PI)));
    FilterState s;
    ASSERT_TRUE(filter.predict(t, &s));
    if (t > 3.0) worst = std::max(worst, std::abs(s.x(kYawRate) - 0.5));
    EXPECT_LE(std::abs(s.x(kYaw)), M_PI + 1e-9);
  }
  EXPECT_LT(worst, 0.05);
}

TEST(TargetFilter, AHeadingFarOffIsGatedAndThePositionStillFused) {
  // A tag decoded a quarter turn off (or a wrong board tag) gives a heading 90 deg away:
  // refused on its own gate, the position of the same detection kept.
  TargetFilter filter{headingConfig()};
  for (int k = 0; k <= 40; ++k) {
    const double t = k * 0.125;
    filter.addMeasurement(withYaw(measure(t, padAt(t)), 0.2));
  }
  FilterState before;
  ASSERT_TRUE(filter.predict(5.125, &before));
  EXPECT_EQ(filter.addMeasurement(withYaw(measure(5.125, padAt(5.125)), 0.2 + M_PI / 2)),
            TargetFilter::Result::kFused);
  FilterState after;
  ASSERT_TRUE(filter.predict(5.125, &after));
  EXPECT_NEAR(after.x(kYaw), 0.2, 0.01);
  EXPECT_NEAR(after.x(kYawRate), 0.0, 0.01);
  EXPECT_NE(after.x.head<3>(), before.x.head<3>());  // the position was fused
}

TEST(TargetFilter, TurnPredictsTheArcWhileBlind) {
  // A pad on a 5 m circle at 1 m/s (0.2 rad/s), seen for 8 s, then blind for 1 s:
  // predicted along the arc, not the tangent (which is 1/2 v^2/r t^2 = 10 cm off).
  TargetFilter filter{headingConfig()};
  const double w = 0.2;
  const auto pad = [w](double t) {
    return Eigen::Vector3d(5.0 * std::sin(w * t), 5.0 * (1.0 - std::cos(w * t)), -2.0);
  };
  for (int k = 0; k <= 64; ++k) {
    const double t = k * 0.125;
    filter.addMeasurement(withYaw(measure(t, pad(t), 0.005), w * t));
  }
  FilterState seen, blind;
  ASSERT_TRUE(filter.predict(8.0, &seen));
  EXPECT_TRUE(seen.heading_observed);
  EXPECT_NEAR(seen.x(kYawRate), w, 0.01);
  ASSERT_TRUE(filter.predict(9.0, &blind));
  EXPECT_LT((blind.x.head<2>() - pad(9.0).head<2>()).norm(), 0.02);
  // The tangent: where the same filter without the heading states puts it.
  FilterConfig tangent;
  TargetFilter straight{tangent};
  for (int k = 0; k <= 64; ++k) straight.addMeasurement(measure(k * 0.125, pad(k * 0.125), 0.005));
  ASSERT_TRUE(straight.predict(9.0, &blind));
  EXPECT_GT((blind.x.head<2>() - pad(9.0).head<2>()).norm(), 0.05);
}

// fuzz_target_filter (make fuzz) found this: a covariance with a positive diagonal but
// indefinite (|off-diagonal| > diagonal) was fused, and the Joseph update's K R K^T term
// then gave the state a negative variance. Reproducer: the fuzzer's config and its last two
// measurements. Such a covariance, or a non-symmetric one, is now refused as invalid.
TEST(TargetFilter, FuzzRegressionIndefiniteCovarianceIsRefused) {
  FilterConfig config;
  config.accel_noise = 8.5820010108635181;
  config.pad_accel_std = 0.0;
  config.pad_accel_tau_s = 0.85799604185638456;
  config.initial_velocity_std = 4.1776274307605012;
  config.gate_chi2 = 64.518215915464367;
  config.max_rejections = 1;
  config.history_s = 7.1222299582173996;
  config.reset_timeout_s = 9.5905378500066707;
  ASSERT_EQ(config.invalidReason(), "");
  TargetFilter filter(config);
  PositionMeasurement first;
  first.stamp = 54.542869248505895;
  first.position = {7.5535634347512435, 2.457106081259461, -13.840694951159286};
  first.covariance =
      Eigen::Vector3d(0.99434336758607456, 0.99434336758607456, 353267.38972125098).asDiagonal();
  EXPECT_EQ(filter.addMeasurement(first), TargetFilter::Result::kStarted);
  PositionMeasurement indefinite;
  indefinite.stamp = 54.903849640662763;
  indefinite.position = Eigen::Vector3d::Constant(12.156862745098039);
  const double d = 2.5852226070742019, c = 4.7142294599588404;
  indefinite.covariance << d, c, 0, c, d, -c, 0, -c, d;  // eigenvalues d +- c sqrt(2), d
  EXPECT_EQ(filter.addMeasurement(indefinite), TargetFilter::Result::kInvalid);
  FilterState s;
  ASSERT_TRUE(filter.predict(indefinite.stamp, &s));
  EXPECT_TRUE(s.P.allFinite());
  EXPECT_GE(s.P.diagonal().minCoeff(), 0.0);
  EXPECT_LT((s.x.head<3>() - first.position).norm(), 1e-9);  // the refused one left no trace
  // Not symmetric: refused too; a valid one is still fused afterwards.
  PositionMeasurement skew = measure(54.95, first.position);
  skew.covariance(0, 1) = 1e-4;
  EXPECT_EQ(filter.addMeasurement(skew), TargetFilter::Result::kInvalid);
  EXPECT_EQ(filter.addMeasurement(measure(55.0, first.position, 0.5)),
            TargetFilter::Result::kFused);
}

// fuzz_target_filter (make fuzz) found this too: with the pad-acceleration state, a 5.6 s gap
// between detections (within reset_timeout_s) gave the fused state a negative variance. The
// Singer process noise was the white-jerk closed form, indefinite once dt nears tau; it is
// now integrated exactly (positive semi-definite for any dt). The fuzzer's sequence:
TEST(TargetFilter, FuzzRegressionLongGapKeepsVariancesPositive) {
  FilterConfig config;
  config.accel_noise = 1.2753465863789346;
  config.pad_accel_std = 4.5883518325347561;
  config.pad_accel_tau_s = 2.1386111986473089;
  config.initial_velocity_std = 9.3326648900728415;
  config.gate_chi2 = 4.863300620995914;
  config.max_rejections = 7;
  config.history_s = 9.9692705149591276;
  config.reset_timeout_s = 6.8912330452133208;
  config.confirm_window_s = 0.0;  // the fuzzer's sequence predates the confirmation of starts
  ASSERT_EQ(config.invalidReason(), "");
  TargetFilter filter(config);
  const auto at = [](double t, const Eigen::Vector3d& p, const Eigen::Vector3d& variance) {
    PositionMeasurement m;
    m.stamp = t;
    m.position = p;
    m.covariance = variance.asDiagonal();
    return m;
  };
  EXPECT_EQ(filter.addMeasurement(at(1700173743.2463982,
                                     {-18.246810631281491, 13.046379606520802, -7.0081148864855898},
                                     {3.0343079003487223, 3.0343079003487223, 2620479.0816791458})),
            TargetFilter::Result::kStarted);
  filter.addVehicleVelocity(1700173743.3120658,
                            {5.070332736809597, 1.5085392793206402, -0.21150857420138891});
  EXPECT_EQ(filter.addMeasurement(at(1700173743.4110317,
                                     {18.716609768937566, -16.530319784649375, 12.850008802728311},
                                     Eigen::Vector3d::Constant(1.1800037218971071))),
            TargetFilter::Result::kGated);
  EXPECT_EQ(filter.addMeasurement(at(1700173743.5666952,
                                     {-6.9554692798707602, -1.9228592611090853, 12.039484586364445},
                                     Eigen::Vector3d::Constant(0.041458449040813979))),
            TargetFilter::Result::kGated);
  const double t = 1700173749.1896536;
  EXPECT_EQ(
      filter.addMeasurement(at(t, {-16.150664412135221, 0.29420056037777087, -5.6469350735964614},
                               Eigen::Vector3d::Constant(3.1789911503605235))),
      TargetFilter::Result::kFused);
  FilterState s;
  ASSERT_TRUE(filter.predict(t, &s));
  EXPECT_TRUE(s.P.allFinite());
  EXPECT_GE(s.P.diagonal().minCoeff(), 0.0);
  // And the prediction over any horizon up to 10 tau stays a covariance (PSD).
  for (double dt : {0.05, 0.37, 1.0, 2.0, 5.0, 10.0, 21.0}) {
    ASSERT_TRUE(filter.predict(t + dt, &s));
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, kStates, kStates>> eig(s.P);
    EXPECT_GE(eig.eigenvalues().minCoeff(), -1e-9 * eig.eigenvalues().maxCoeff()) << "dt " << dt;
  }
}

// fuzz_target_filter (make fuzz), third find: a vehicle velocity of -1.09e308 m/s (finite, so
// accepted) made the integrated displacement infinite and the predicted state non-finite.
// Absurd velocities are ignored now, and absurd positions or covariances refused. The
// fuzzer's config and the calls that matter:
TEST(TargetFilter, FuzzRegressionAbsurdInputsLeaveTheStateFinite) {
  FilterConfig config;
  config.accel_noise = 1.2753465863789346;
  config.pad_accel_std = 4.5883518325347561;
  config.pad_accel_tau_s = 2.1386111986473089;
  config.initial_velocity_std = 9.3326648900728415;
  config.gate_chi2 = 4.863300620995914;
  config.max_rejections = 7;
  config.history_s = 9.9692705149591276;
  config.reset_timeout_s = 6.8912330452133208;
  config.confirm_window_s = 0.0;  // the fuzzer's sequence predates the confirmation of starts
  TargetFilter filter(config);
  PositionMeasurement m;
  m.stamp = 1700173753.8659928;
  m.position = {12.25276294264448, -2.2589724480905886, -15.023996068154975};
  m.covariance = Eigen::Matrix3d::Identity() * 0.12690131392608153;
  EXPECT_EQ(filter.addMeasurement(m), TargetFilter::Result::kStarted);
  filter.addVehicleVelocity(1700173753.8813946, {-9.1482737183405014, 5.0807981998681928, 0.0});
  m.stamp = 1700173756.8559165;
  m.position = {17.811936601740172, 10.234034103613464, -9.1194718939377761};
  m.covariance = Eigen::Matrix3d::Identity() * 1.2506632632732519;
  EXPECT_EQ(filter.addMeasurement(m), TargetFilter::Result::kFused);
  const double t = 1700173756.916697;
  filter.addVehicleVelocity(t, {-5.7777392130241552, -1.089807088966652e+308, 0.15102013333119668});
  EXPECT_LT(filter.newestVehicleVelocity(), t);  // ignored
  FilterState s;
  ASSERT_TRUE(filter.predict(t, &s));
  EXPECT_TRUE(s.x.allFinite());
  EXPECT_TRUE(s.P.allFinite());
  // Absurd but finite measurements are refused, not fused into inf or NaN.
  PositionMeasurement far = m;
  far.stamp = t + 0.01;
  far.position.x() = 1e300;
  EXPECT_EQ(filter.addMeasurement(far), TargetFilter::Result::kInvalid);
  PositionMeasurement loose = m;
  loose.stamp = t + 0.02;
  loose.covariance = Eigen::Matrix3d::Identity() * 1e300;
  EXPECT_EQ(filter.addMeasurement(loose), TargetFilter::Result::kInvalid);
  ASSERT_TRUE(filter.predict(t + 0.1, &s));
  EXPECT_TRUE(s.x.allFinite());
  EXPECT_TRUE(s.P.allFinite());
}

// The exact Singer noise against its closed form for the acceleration's own variance, and
// the known small-dt limit (white jerk) of the position/velocity terms.
TEST(TargetFilter, SingerProcessNoiseMatchesItsLimits) {
  FilterConfig config;
  config.accel_noise = 1e-9;  // the Singer part alone
  config.pad_accel_std = 0.5;
  config.pad_accel_tau_s = 2.0;
  TargetFilter filter(config);
  PositionMeasurement m;
  m.stamp = 0.0;
  m.position.setZero();
  m.covariance = Eigen::Matrix3d::Identity() * 1e-4;
  ASSERT_EQ(filter.addMeasurement(m), TargetFilter::Result::kStarted);
  const double s2 = 0.25, tau = 2.0, j = 2.0 * s2 / tau;
  for (double dt : {0.01, 0.5, 3.0, 30.0}) {
    FilterState s;
    ASSERT_TRUE(filter.predict(dt, &s));
    // P_aa = e^(-2 dt/tau) P_aa(0) + sigma^2 (1 - e^(-2 dt/tau)) = sigma^2 (start at sigma^2).
    EXPECT_NEAR(s.P(6, 6), s2, 1e-9 * s2) << "dt " << dt;
  }
  // dt << tau: the noise added to p is ~ j dt^5 / 20 plus the initial acceleration
  // variance carried, sigma^2 (tau (dt - tau (1 - e^(-dt/tau))))^2.
  const double dt = 0.01;
  FilterState s;
  ASSERT_TRUE(filter.predict(dt, &s));
  const double carried = s2 * std::pow(tau * (dt - tau * (1.0 - std::exp(-dt / tau))), 2);
  const double v0 = FilterConfig().initial_velocity_std;
  EXPECT_NEAR(s.P(0, 0) - 1e-4 - v0 * v0 * dt * dt - carried, j * std::pow(dt, 5) / 20.0,
              1e-3 * j * std::pow(dt, 5));
}

TEST(TargetFilter, ResetsCleanlyAfterALongLoss) {
  TargetFilter filter{FilterConfig()};  // reset_timeout_s = 2
  for (int k = 0; k < 16; ++k) filter.addMeasurement(measure(k * 0.125, padAt(k * 0.125)));
  EXPECT_FALSE(filter.expire(3.5));
  EXPECT_TRUE(filter.initialised());
  EXPECT_TRUE(filter.expire(4.0));
  EXPECT_FALSE(filter.initialised());
  FilterState s;
  EXPECT_FALSE(filter.predict(4.0, &s));
  // A detection after the loss starts afresh: no stale velocity carried over.
  EXPECT_EQ(filter.addMeasurement(measure(4.5, {0.0, 0.0, -2.0})), TargetFilter::Result::kStarted);
  ASSERT_TRUE(filter.predict(4.5, &s));
  EXPECT_EQ(s.x.tail<3>().norm(), 0.0);
  // Without expire(): a measurement after the timeout restarts the filter too.
  EXPECT_EQ(filter.addMeasurement(measure(7.0, {0.0, 0.0, -2.0})), TargetFilter::Result::kStarted);
}

}  // namespace
}  // namespace pad_estimator
