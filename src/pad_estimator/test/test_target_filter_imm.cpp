// The interacting multiple model (steady + manoeuvring + sway bank) form of the target filter, on
// synthetic streams: which model wins where, what each costs, and that the mixture keeps
// the single filter's invariants (out-of-order replay, heading wrap).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "filter_test_stream.h"
#include "pad_estimator/target_filter.h"

namespace pad_estimator {
namespace {

// m/s per axis, the noise of each of SITL's vehicle velocity samples (landing_sim's
// local position estimator), FilterConfig::vehicle_velocity_std's default.
constexpr double kSitlVelocityNoise = 0.02;

// The SITL filter (launch/config/sitl/tag_servo.yaml) without and with the IMM (here a 5 s
// switch time; SITL uses 10 s).
FilterConfig singer() {
  FilterConfig c;
  c.pad_accel_std = 0.2;
  c.pad_accel_tau_s = 5.0;
  c.accel_noise = 0.05;
  c.pad_yaw_rate_std = 0.3;
  c.pad_yaw_rate_tau_s = 20.0;
  return c;
}
FilterConfig imm() {
  FilterConfig c = singer();
  c.maneuver_switch_s = 5.0;
  return c;
}
// And with the SITL sway bank: 9 periods over 4-20 s (4.0, 4.9, 6.0, 7.3, 8.9 ... 20 s),
// the periods, std and damping FilterConfig's defaults, as SITL's.
FilterConfig swayImm() {
  FilterConfig c = imm();
  c.sway_models = 9;
  return c;
}

using Path = std::function<Eigen::Vector3d(double)>;  // pad relative to a hovering vehicle

struct Flight {
  double tracking = 0.0;              // m, RMS of the latency-compensated prediction, seen
  double blind = 0.0;                 // m, error of the prediction `blind_s` after the last capture
  double maneuver_probability = 0.0;  // mean while seen (after the first seconds)
  double sway_probability = 0.0;      // idem
  double sway_period = 0.0;           // s, the likeliest sway model's period when last seen
};

// 15 Hz detections with 0.3 s latency and `sigma` noise for `seen_s`, the output predicted
// at 50 Hz; then no detection, and the prediction blind_s after the last capture.
Flight fly(const FilterConfig& config, const Path& pad, unsigned seed, double seen_s = 10.0,
           double blind_s = 2.0, double sigma = 0.01) {
  TargetFilter filter{config};
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  const double period = 1.0 / 15.0, latency = 0.3;
  Flight r;
  double sq = 0.0, mu = 0.0;
  int n = 0, next = 0;
  for (int step = 0; step * 0.02 <= seen_s + latency; ++step) {
    const double now = step * 0.02;
    for (; next * period + latency <= now + 1e-9 && next * period <= seen_s; ++next) {
      const double t = next * period;
      filter.addMeasurement(
          measure(t, pad(t) + Eigen::Vector3d(noise(rng), noise(rng), 0.0), sigma));
    }
    FilterState s;
    if (now > 4.0 && filter.predict(now, &s)) {
      sq += (s.x.head<2>() - pad(now).head<2>()).squaredNorm();
      mu += s.maneuver_probability;
      r.sway_probability += s.sway_probability;
      r.sway_period = s.sway_period_s;
      ++n;
    }
  }
  const double last = filter.lastFusedStamp();
  FilterState s;
  EXPECT_TRUE(filter.predict(last + blind_s, &s));
  r.tracking = std::sqrt(sq / std::max(n, 1));
  r.blind = (s.x.head<2>() - pad(last + blind_s).head<2>()).norm();
  r.maneuver_probability = mu / std::max(n, 1);
  r.sway_probability /= std::max(n, 1);
  return r;
}

// RMS over seeds of each figure.
// (The probabilities and the period: their means.)
Flight rmsOverSeeds(const FilterConfig& config, const Path& pad, int seeds = 20) {
  Flight rms;
  for (int k = 0; k < seeds; ++k) {
    const Flight r = fly(config, pad, 100 + k);
    rms.tracking += r.tracking * r.tracking / seeds;
    rms.blind += r.blind * r.blind / seeds;
    rms.maneuver_probability += r.maneuver_probability / seeds;
    rms.sway_probability += r.sway_probability / seeds;
    rms.sway_period += r.sway_period / seeds;
  }
  rms.tracking = std::sqrt(rms.tracking);
  rms.blind = std::sqrt(rms.blind);
  return rms;
}

Eigen::Vector3d straight(double t) { return {1.0 + 0.5 * t, -0.5, -2.0}; }
// A deck swaying sideways: 1 m amplitude, 8 s period (0.62 m/s^2 at the extremes).
Eigen::Vector3d sway(double t) { return {0.3 * t, std::sin(2.0 * M_PI * t / 8.0), -2.0}; }

TEST(TargetFilterImm, SteadyPadIsPredictedBlindWithoutTheSingerWander) {
  // random_055 of seed 1 (a straight 0.51 m/s pad) drifted 16 cm in a 2.4 s blind descent:
  // the Singer state's few cm/s^2 of wander, extrapolated. The steady model has none.
  const Flight one = rmsOverSeeds(singer(), straight);
  const Flight two = rmsOverSeeds(imm(), straight);
  EXPECT_LT(two.maneuver_probability, 0.2);
  EXPECT_LT(two.blind, 0.6 * one.blind) << two.blind << " vs " << one.blind;
  EXPECT_LE(two.tracking, one.tracking) << two.tracking << " vs " << one.tracking;
}

TEST(TargetFilterImm, StandingPadToo) {
  const Path still = [](double) { return Eigen::Vector3d(0.2, -0.1, -1.5); };
  const Flight one = rmsOverSeeds(singer(), still);
  const Flight two = rmsOverSeeds(imm(), still);
  EXPECT_LT(two.maneuver_probability, 0.2);
  EXPECT_LT(two.blind, 0.6 * one.blind) << two.blind << " vs " << one.blind;
}

TEST(TargetFilterImm, SwayingPadIsTrackedByTheManoeuvringModel) {
  // Without an acceleration state the sway's 0.62 m/s^2 is a lag; the IMM follows it
  // nearly as well as the Singer filter alone, because the manoeuvring model wins.
  FilterConfig steady = singer();
  steady.pad_accel_std = 0.0;
  const Flight none = rmsOverSeeds(steady, sway);
  const Flight one = rmsOverSeeds(singer(), sway);
  const Flight two = rmsOverSeeds(imm(), sway);
  EXPECT_GT(two.maneuver_probability, 0.5);
  EXPECT_LT(one.tracking, 0.7 * none.tracking) << one.tracking << " vs " << none.tracking;
  EXPECT_LT(two.tracking, 1.2 * one.tracking) << two.tracking << " vs " << one.tracking;
}

TEST(TargetFilterImm, AMildSwayIsNotDilutedByTheSteadyModel) {
  // narrow_camera_sway.yaml's deck: 0.5 m, 10 s (0.2 m/s^2, the Singer std). With the
  // steady model as free as the other (steady_accel_noise = accel_noise) it followed the
  // sway as well, neither won, and the mixture halved the acceleration fed forward (SITL
  // descent RMS 3.8 -> 5.9 cm); quieter, it loses on the sway.
  const Path mild = [](double t) {
    return Eigen::Vector3d(0.3 * t, 0.5 * std::sin(2.0 * M_PI * t / 10.0), -2.0);
  };
  FilterConfig steady = singer();
  steady.pad_accel_std = 0.0;
  const Flight none = rmsOverSeeds(steady, mild);
  const Flight one = rmsOverSeeds(singer(), mild);
  const Flight two = rmsOverSeeds(imm(), mild);
  FilterConfig free_steady = imm();
  free_steady.steady_accel_noise = free_steady.accel_noise;
  const Flight diluted = rmsOverSeeds(free_steady, mild);
  EXPECT_GT(two.maneuver_probability, 0.5);
  EXPECT_LT(diluted.maneuver_probability, 0.4);
  EXPECT_LT(two.tracking, 1.1 * one.tracking) << two.tracking << " vs " << one.tracking;
  EXPECT_LT(two.tracking, diluted.tracking) << two.tracking << " vs " << diluted.tracking;
  EXPECT_LT(two.tracking, 0.95 * none.tracking) << two.tracking << " vs " << none.tracking;
}

TEST(TargetFilterImm, AStrongSwayIsPredictedOverTheLatencyByTheSwayModels) {
  // random_056 of eval-random seed 1 was held: a 1.14 m sway of 5.86 s, 0.41 s late, that
  // the Singer state trailed by about a second. Here 1.14 m every 5.4 s (1.5 m/s^2 at the
  // extremes), a period between two of the bank's (4.9 and 6.0 s): the sway model that is
  // nearest holds the sinusoid, so its acceleration turns with the sway's instead of
  // trailing it, and the 0.3 s latency is predicted over without that lag.
  const Path strong = [](double t) {
    return Eigen::Vector3d(0.48 * t, 1.14 * std::sin(2.0 * M_PI * t / 5.4), -2.5);
  };
  const Flight two = rmsOverSeeds(imm(), strong);
  const Flight bank = rmsOverSeeds(swayImm(), strong);
  EXPECT_GT(bank.sway_probability, 0.5);  // the sway models hold it
  EXPECT_GE(bank.sway_period, 4.0);       // the mean over the seeds: of the two models nearest 5 s
  EXPECT_LE(bank.sway_period, 6.0);
  EXPECT_LT(bank.tracking, 0.5 * two.tracking) << bank.tracking << " vs " << two.tracking;
}

TEST(TargetFilterImm, TheSwayModelsLeaveASteadyPadAlone) {
  // A pad that drives straight or stands is not taken for a sway: the steady model keeps
  // winning, and the blind prediction (random_055's failure) is as good as without them.
  const Path still = [](double) { return Eigen::Vector3d(0.2, -0.1, -1.5); };
  for (const Path& pad : {Path(straight), still}) {
    const Flight two = rmsOverSeeds(imm(), pad);
    const Flight bank = rmsOverSeeds(swayImm(), pad);
    EXPECT_LT(bank.maneuver_probability, 0.2);
    EXPECT_LT(bank.sway_probability, 0.2);
    EXPECT_LT(bank.blind, 1.2 * two.blind) << bank.blind << " vs " << two.blind;
    EXPECT_LT(bank.tracking, 1.2 * two.tracking) << bank.tracking << " vs " << two.tracking;
  }
}

TEST(TargetFilterImm, AQuietSwayModelKeepsTheSwayThroughItsZeroCrossings) {
  // random_100 of eval-random seed 1: a pad driving at 0.75 m/s while swaying 1.4 m every
  // 11.59 s (0.41 m/s^2 peak), 28 Hz detections of 3 mm 0.16 s late, the SITL bank (10 s
  // switch). Where the sway's acceleration passes through zero the sway and steady models
  // predict alike; with the manoeuvring model's white acceleration the sway models were
  // the looser and lost: the manoeuvring probability fell to 0.04 at the crossings, the
  // acceleration stayed at zero for half a second after each, and over three 30 s runs
  // the acceleration's RMS error was 0.066 m/s^2. With the steady model's white
  // acceleration they keep the mixture through the crossings (lowest 0.15, 0.039 m/s^2).
  FilterConfig c = swayImm();
  c.maneuver_switch_s = 10.0;
  const double amplitude = 1.4, w = 2.0 * M_PI / 11.59, speed = 0.75, sigma = 0.003;
  const double period = 1.0 / 28.0, latency = 0.16;
  double lowest = 1.0, sq = 0.0;
  int n = 0;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    TargetFilter filter{c};
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, sigma);
    int next = 0;
    for (int step = 0; step * 0.02 <= 30.0; ++step) {
      const double now = step * 0.02;
      for (; next * period + latency <= now + 1e-9; ++next) {
        const double t = next * period;
        const Eigen::Vector3d p(speed * t, amplitude * std::sin(w * t), -2.0);
        filter.addMeasurement(measure(t, p + Eigen::Vector3d(noise(rng), noise(rng), 0.0), sigma));
      }
      FilterState s;
      if (now < 4.0 || !filter.predict(now, &s)) continue;
      lowest = std::min(lowest, s.maneuver_probability);
      const double truth = -amplitude * w * w * std::sin(w * now);
      sq += std::pow(filter.padAcceleration(s).y() - truth, 2);
      ++n;
    }
  }
  ASSERT_GT(n, 0);
  EXPECT_GT(lowest, 0.1);  // 0.04 with the sway models as loose as the Singer one
  EXPECT_LT(std::sqrt(sq / n), 0.05) << "acceleration RMS error, m/s^2 (0.066 as loose)";
}

// A vehicle descending over a swaying pad, seen close: narrow_camera_sway's last second
// before the tag leaves the image (a 0.5 m amplitude, 10 s period sway across a pad
// driving at 0.3 m/s; 15 Hz detections good to 0.5 mm, 0.2 s late), with the vehicle's
// velocity known only from SITL's samples (30 Hz, 0.02 m/s of noise each). The vehicle
// follows the pad, so the relative position stays small. Returns the mean NIS of the
// detections (the prediction to each capture against it; 3 when the covariance is
// right) and the RMS error of the pad's acceleration across the sway.
struct CloseFlight {
  double nis = 0.0;
  double acceleration_rms = 0.0;
  int detections = 0;  // the detections the mean NIS is over
};
CloseFlight flyClose(double vehicle_velocity_std, unsigned seed) {
  FilterConfig c = swayImm();
  c.maneuver_switch_s = 10.0;
  c.vehicle_velocity_std = vehicle_velocity_std;
  TargetFilter filter{c};
  std::mt19937 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double amplitude = 0.5, w = 2.0 * M_PI / 10.0, speed = 0.3, sigma = 0.0005;
  const double period = 1.0 / 15.0, latency = 0.2, velocity_period = 1.0 / 30.0;
  const auto pad = [&](double t) {
    return Eigen::Vector2d(speed * t, amplitude * std::sin(w * t));
  };
  const auto pad_velocity = [&](double t) {
    return Eigen::Vector2d(speed, amplitude * w * std::cos(w * t));
  };
  // The vehicle lags the pad by 0.3 s, as a tracking vehicle does.
  const auto vehicle = [&](double t) { return pad(t - 0.3); };
  const auto vehicle_velocity = [&](double t) { return pad_velocity(t - 0.3); };
  CloseFlight r;
  double sq = 0.0;
  int fused = 0, predicted = 0, next = 0, next_velocity = 0;
  for (int step = 0; step * 0.02 <= 30.0; ++step) {
    const double now = step * 0.02;
    for (; next_velocity * velocity_period <= now + 1e-9; ++next_velocity) {
      const double t = next_velocity * velocity_period;
      const Eigen::Vector2d v =
          vehicle_velocity(t) + kSitlVelocityNoise * Eigen::Vector2d(unit(rng), unit(rng));
      filter.addVehicleVelocity(t, Eigen::Vector3d(v.x(), v.y(), 0.0));
    }
    for (; next * period + latency <= now + 1e-9; ++next) {
      const double t = next * period;
      const Eigen::Vector2d rel = pad(t) - vehicle(t);
      const Eigen::Vector3d truth(rel.x(), rel.y(), -0.7);
      const PositionMeasurement m =
          measure(t, truth + sigma * Eigen::Vector3d(unit(rng), unit(rng), unit(rng)), sigma);
      FilterState s;
      if (t > 4.0 && filter.predict(t, &s)) {
        const Eigen::Vector3d e = m.position - s.x.head<3>();
        const Eigen::Matrix3d S = s.P.topLeftCorner<3, 3>() + m.covariance;
        r.nis += e.dot(S.ldlt().solve(e));
        ++fused;
      }
      filter.addMeasurement(m);
    }
    FilterState s;
    if (now < 4.0 || !filter.predict(now, &s)) continue;
    const double truth = -amplitude * w * w * std::sin(w * now);
    sq += std::pow(filter.padAcceleration(s).y() - truth, 2);
    ++predicted;
  }
  r.detections = fused;
  r.nis /= std::max(fused, 1);
  r.acceleration_rms = std::sqrt(sq / std::max(predicted, 1));
  return r;
}

TEST(TargetFilterImm, TheVehicleVelocitysNoiseIsInThePrediction) {
  CloseFlight modelled, exact;
  const int seeds = 3;
  int detections = 0;
  for (unsigned seed = 1; seed <= seeds; ++seed) {
    const CloseFlight a = flyClose(kSitlVelocityNoise, seed);
    const CloseFlight b = flyClose(0.0, seed);
    detections += a.detections;
    modelled.nis += a.nis / seeds;
    exact.nis += b.nis / seeds;
    modelled.acceleration_rms += a.acceleration_rms / seeds;
    exact.acceleration_rms += b.acceleration_rms / seeds;
  }
  // About 390 detections per run: a consistent filter's mean NIS over all of them is below
  // 3 + 2.33 sqrt(6 / n) (3.17 here), the 99 % bound of a mean of n chi-square(3) values.
  ASSERT_GT(detections, 0);
  const double nis_bound = 3.0 + 2.33 * std::sqrt(6.0 / detections);
  EXPECT_LT(modelled.nis, nis_bound) << "the prediction is too sure of itself";
  EXPECT_GT(exact.nis, nis_bound) << "without it (the vehicle's velocity taken as exact)";
  // And the sway's acceleration, which the mixture reads from these detections, is the
  // better for it (0.034 against 0.055 m/s^2 when written).
  EXPECT_LT(modelled.acceleration_rms, 0.8 * exact.acceleration_rms)
      << modelled.acceleration_rms << " against " << exact.acceleration_rms << " m/s^2";
}

TEST(TargetFilterImm, AMildSwayIsStillFollowed) {
  // The Singer model's own case (1 m every 8 s, 0.62 m/s^2): the bank holds it at least
  // as well.
  const Flight two = rmsOverSeeds(imm(), sway);
  const Flight bank = rmsOverSeeds(swayImm(), sway);
  EXPECT_LT(bank.tracking, two.tracking) << bank.tracking << " vs " << two.tracking;
}

TEST(TargetFilterImm, TheSwayCovarianceStaysACovarianceOverAnyGap) {
  // The oscillator's noise is integrated by quadrature: positive semi-definite however long
  // the prediction, up to many periods.
  TargetFilter filter{swayImm()};
  for (int k = 0; k < 60; ++k) filter.addMeasurement(measure(0.1 * k, sway(0.1 * k), 0.01));
  for (double dt : {0.01, 0.37, 2.0, 7.0, 30.0, 200.0}) {
    FilterState s;
    ASSERT_TRUE(filter.predict(5.9 + dt, &s));
    ASSERT_TRUE(s.P.allFinite()) << dt;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, kStates, kStates>> eig(s.P);
    EXPECT_GE(eig.eigenvalues().minCoeff(), -1e-9 * eig.eigenvalues().maxCoeff()) << "dt " << dt;
  }
}

TEST(TargetFilterImm, TheSwayBankNeedsTheImmAndSaneValues) {
  FilterConfig c = swayImm();
  EXPECT_EQ(c.invalidReason(), "");
  EXPECT_NEAR(c.swayPeriod(0), 4.0, 1e-12);
  EXPECT_NEAR(c.swayPeriod(8), 20.0, 1e-9);
  EXPECT_NEAR(c.swayPeriod(4), std::sqrt(80.0), 1e-9);  // geometric spacing
  c.maneuver_switch_s = 0.0;
  EXPECT_NE(c.invalidReason().find("sway_models > 0 needs maneuver_switch_s > 0"),
            std::string::npos);
  c = swayImm();
  c.sway_period_max_s = 3.0;  // below the minimum
  EXPECT_NE(c.invalidReason().find("sway_period"), std::string::npos);
  c = swayImm();
  c.sway_damping = 1.0;
  EXPECT_NE(c.invalidReason().find("sway_damping"), std::string::npos);
  c = swayImm();
  c.sway_accel_std = 0.0;
  EXPECT_NE(c.invalidReason().find("sway_accel_std"), std::string::npos);
  c = swayImm();
  c.sway_models = -1;
  EXPECT_NE(c.invalidReason().find("sway_models"), std::string::npos);
}

TEST(TargetFilterImm, OneModelWhenTheSwitchTimeIsZero) {
  TargetFilter filter{singer()};
  EXPECT_FALSE(filter.mixesModels());
  for (int k = 0; k < 20; ++k) filter.addMeasurement(measure(0.1 * k, straight(0.1 * k), 0.01));
  FilterState s;
  ASSERT_TRUE(filter.predict(2.0, &s));
  EXPECT_EQ(s.maneuver_probability, 1.0);
}

TEST(TargetFilterImm, NeedsTheSingerStateAndABoundedSwitchTime) {
  FilterConfig c = imm();
  EXPECT_EQ(c.invalidReason(), "");
  c.pad_accel_std = 0.0;
  EXPECT_NE(c.invalidReason().find("maneuver_switch_s > 0 needs pad_accel_std > 0"),
            std::string::npos);
  c = imm();
  c.maneuver_switch_s = -1.0;
  EXPECT_NE(c.invalidReason(), "");
  c.maneuver_switch_s = std::nan("");
  EXPECT_NE(c.invalidReason(), "");
  c = imm();
  c.steady_accel_noise = 2.0 * c.accel_noise;  // the steady model must be the quieter
  EXPECT_NE(c.invalidReason().find("steady_accel_noise"), std::string::npos);
  c.steady_accel_noise = 0.0;
  EXPECT_NE(c.invalidReason().find("steady_accel_noise"), std::string::npos);
}

TEST(TargetFilterImm, OutOfOrderMeasurementsGiveTheInOrderResult) {
  std::vector<PositionMeasurement> ms;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  for (int k = 0; k < 60; ++k) {
    const double t = k * 0.1;
    ms.push_back(measure(t, sway(t) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)), 0.01));
  }
  for (const FilterConfig& config : {imm(), swayImm()}) {
    TargetFilter in_order{config}, shuffled{config};
    for (const auto& m : ms) in_order.addMeasurement(m);
    std::vector<PositionMeasurement> late = ms;  // each second one arrives a frame late
    for (std::size_t k = 1; k + 1 < late.size(); k += 2) std::swap(late[k], late[k + 1]);
    for (const auto& m : late) shuffled.addMeasurement(m);
    FilterState a, b;
    ASSERT_TRUE(in_order.predict(6.5, &a));
    ASSERT_TRUE(shuffled.predict(6.5, &b));
    EXPECT_LT((a.x - b.x).norm(), 1e-9);
    EXPECT_LT((a.P - b.P).norm(), 1e-12);
    EXPECT_NEAR(a.maneuver_probability, b.maneuver_probability, 1e-12);
    EXPECT_NEAR(a.sway_probability, b.sway_probability, 1e-12);
  }
}

TEST(TargetFilterImm, HeadingWrapsThroughPiWithoutAJump) {
  // A pad turning on the spot at 0.5 rad/s through +-pi: the two models may wrap the
  // heading at different detections; their mixture must not average +pi and -pi to 0.
  TargetFilter filter{imm()};
  double worst = 0.0;
  for (int k = 0; k <= 160; ++k) {
    const double t = k * 0.125;
    PositionMeasurement m = measure(t, {1.0, -0.5, -3.0}, 0.02);
    m.has_yaw = true;
    m.yaw = std::remainder(2.5 + 0.5 * t, 2 * M_PI);
    m.yaw_variance = 0.01 * 0.01;
    filter.addMeasurement(m);
    FilterState s;
    ASSERT_TRUE(filter.predict(t, &s));
    if (t > 3.0) {
      worst = std::max(worst, std::abs(s.x(kYawRate) - 0.5));
      EXPECT_LT(std::abs(std::remainder(s.x(kYaw) - m.yaw, 2 * M_PI)), 0.05) << t;
    }
    EXPECT_LE(std::abs(s.x(kYaw)), M_PI + 1e-9);
  }
  EXPECT_LT(worst, 0.05);
}

}  // namespace
}  // namespace pad_estimator
