// The velocity-disturbance observer on simulated vehicles: a first-order lag with dead
// time (the model VelocityResponse identifies) pushed by a gust its autopilot does not
// reject, with and without the observer in a position loop.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <random>
#include <vector>

#include "landing_fsm/velocity_disturbance.h"

namespace landing_fsm {
namespace {

constexpr double kDt = 1.0 / 30.0;  // s, landing_fsm's control rate

// A vehicle whose velocity follows the setpoint as tau dv/dt = u(t - dead) - v + tau a,
// a the unrejected acceleration (drag x the wind its autopilot has not estimated).
struct LaggedVehicle {
  double tau, dead;
  std::vector<Eigen::Vector2d> sent;
  Eigen::Vector2d v = Eigen::Vector2d::Zero(), p = Eigen::Vector2d::Zero();
  // m/s^2, the mean acceleration over the last step (what an IMU averaged over the tick
  // reads, half a tick late).
  Eigen::Vector2d a = Eigen::Vector2d::Zero();

  void step(const Eigen::Vector2d& command, const Eigen::Vector2d& accel) {
    sent.push_back(command);
    const int delay = static_cast<int>(std::lround(dead / kDt));
    const int k = static_cast<int>(sent.size()) - 1;
    const Eigen::Vector2d applied = k >= delay ? sent[k - delay] : Eigen::Vector2d::Zero();
    const double a = std::exp(-kDt / tau);
    const Eigen::Vector2d target = applied + tau * accel;  // steady state of the lag
    p += v * kDt;
    const Eigen::Vector2d before = v;
    v = target + a * (v - target);
    this->a = (v - before) / kDt;
  }
};

TEST(VelocityDisturbance, NoDisturbanceGivesNoEstimateWhateverTheCommands) {
  const double tau = 0.6, dead = 0.1;
  LaggedVehicle vehicle{tau, dead, {}};
  VelocityDisturbance observer;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  Eigen::Vector2d command = Eigen::Vector2d::Zero();
  double worst = 0.0;
  for (int k = 0; k < 600; ++k) {
    // (The first second at zero: the vehicle starts on the setpoint it was given.)
    if (k % 45 == 0 && k > 30) command = Eigen::Vector2d(u(rng), u(rng));
    observer.add(k * kDt, command, vehicle.v, tau, dead);
    worst = std::max(worst, observer.estimate().norm());
    vehicle.step(command, Eigen::Vector2d::Zero());
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(VelocityDisturbance, ConvergesToTheVelocityAGustAdds) {
  const double tau = 0.75, dead = 0.1;
  LaggedVehicle vehicle{tau, dead, {}};
  VelocityDisturbance observer;
  const Eigen::Vector2d accel(0.2, -0.1);  // m/s^2: 0.67 m/s of gust x drag 0.3
  for (int k = 0; k < 300; ++k) {
    observer.add(k * kDt, Eigen::Vector2d::Zero(), vehicle.v, tau, dead);
    vehicle.step(Eigen::Vector2d::Zero(), accel);
  }
  // Steady state: the vehicle drifts at tau a.
  EXPECT_NEAR(observer.estimate().x(), tau * accel.x(), 1e-3);
  EXPECT_NEAR(observer.estimate().y(), tau * accel.y(), 1e-3);
}

// A P position loop (the law's kp) holding the vehicle over a fixed point in gusts
// (Gauss-Markov, 2 s correlation, 0.9 m/s std, drag 0.3, rejected by the autopilot's own
// wind estimate with a 1.5 s lag: the simulator's vehicle), with and without the
// observer's estimate taken off the command.
// With `accel_bias`, the observer also reads the vehicle's acceleration, biased by it
// (m/s^2; NaN: no acceleration).
double rmsPositionError(bool observe, double tau, double dead, double model_error = 1.0,
                        double accel_bias = std::nan("")) {
  LaggedVehicle vehicle{tau, dead, {}};
  VelocityDisturbanceConfig config;
  config.limit = 5.0;  // the bound is tested apart
  // Faster than the default: this vehicle is exactly the model, so only the velocity
  // noise limits the observer's bandwidth.
  config.filter_tau_s = 0.2;
  const bool accelerometer = std::isfinite(accel_bias);
  VelocityDisturbance observer(config);
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  const double gust_tau = 2.0, gust_std = 0.9, drag = 0.3, kp = 1.2;
  const double phi = std::exp(-kDt / gust_tau);
  const double reject = 1.0 - std::exp(-kDt / 1.5);
  Eigen::Vector2d gust = Eigen::Vector2d::Zero(), rejected = Eigen::Vector2d::Zero();
  double sum = 0.0;
  int count = 0;
  for (int k = 0; k < 3600; ++k) {
    gust = phi * gust + gust_std * std::sqrt(1.0 - phi * phi) * Eigen::Vector2d(n(rng), n(rng));
    Eigen::Vector2d command = -kp * vehicle.p;
    if (observe) command -= observer.estimate();
    // The velocity estimate's white noise (the simulator's 0.02 m/s).
    const std::optional<Eigen::Vector2d> acceleration =
        accelerometer
            ? std::optional<Eigen::Vector2d>(vehicle.a + Eigen::Vector2d(accel_bias, -accel_bias) +
                                             0.01 * Eigen::Vector2d(n(rng), n(rng)))
            : std::nullopt;
    observer.add(k * kDt, command, vehicle.v + 0.02 * Eigen::Vector2d(n(rng), n(rng)),
                 model_error * tau, model_error * dead, acceleration);
    rejected += reject * (gust - rejected);
    vehicle.step(command, drag * (gust - rejected));
    if (k > 300) {
      sum += vehicle.p.squaredNorm();
      ++count;
    }
  }
  return std::sqrt(sum / count);
}

TEST(VelocityDisturbance, TakingTheEstimateOffTheCommandHalvesTheGustError) {
  for (double tau : {0.3, 0.6, 0.9}) {
    const double without = rmsPositionError(false, tau, 0.1);
    const double with = rmsPositionError(true, tau, 0.1);
    EXPECT_LT(with, 0.5 * without) << "tau " << tau << ": " << with << " vs " << without;
    // A model 30 % off (slower or faster than the vehicle) still helps.
    for (double model_error : {0.7, 1.3}) {
      const double off = rmsPositionError(true, tau, 0.1, model_error);
      EXPECT_LT(off, 0.8 * without)
          << "tau " << tau << " model x" << model_error << ": " << off << " vs " << without;
    }
  }
}

TEST(VelocityDisturbance, TheAccelerometerCutsTheGustErrorFurther) {
  // Printed for docs/results.md: the RMS position error with the velocity-only observer
  // and with the accelerometer (0.01 m/s^2 noise), unbiased and with the 0.09 m/s^2 an
  // attitude error of 0.5 deg reads.
  for (double tau : {0.3, 0.6, 0.9}) {
    const double velocity_only = rmsPositionError(true, tau, 0.1);
    const double accel = rmsPositionError(true, tau, 0.1, 1.0, 0.0);
    const double biased = rmsPositionError(true, tau, 0.1, 1.0, 0.09);
    std::printf("tau %.1f: rms %.2f cm velocity only, %.2f cm accelerometer, %.2f cm biased\n", tau,
                100.0 * velocity_only, 100.0 * accel, 100.0 * biased);
    EXPECT_LT(accel, 0.8 * velocity_only) << "tau " << tau;
    EXPECT_LT(biased, 0.8 * velocity_only) << "tau " << tau;
    for (double model_error : {0.7, 1.3}) {
      const double off = rmsPositionError(true, tau, 0.1, model_error, 0.0);
      EXPECT_LT(off, rmsPositionError(false, tau, 0.1))
          << "tau " << tau << " model x" << model_error;
    }
  }
}

TEST(VelocityDisturbance, AnAccelerometerBiasIsRemovedNotTakenForAGust) {
  // A vehicle hovering in still air whose accelerometer reads an attitude error of
  // 0.5 deg (0.09 m/s^2): the complementary filter learns the bias, and the estimate
  // returns to zero within a few crossovers.
  const double tau = 0.7, dead = 0.1;
  LaggedVehicle vehicle{tau, dead, {}};
  VelocityDisturbance observer;
  const Eigen::Vector2d bias(0.09, -0.05);
  double late_worst = 0.0;
  for (int k = 0; k < 900; ++k) {
    observer.add(k * kDt, Eigen::Vector2d::Zero(), vehicle.v, tau, dead, vehicle.a + bias);
    if (k * kDt > 15.0) late_worst = std::max(late_worst, observer.estimate().norm());
    vehicle.step(Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  }
  EXPECT_TRUE(observer.fromAcceleration());
  EXPECT_LT(late_worst, 0.005);
  EXPECT_NEAR(observer.accelerationBias().x(), bias.x(), 1e-3);
  EXPECT_NEAR(observer.accelerationBias().y(), bias.y(), 1e-3);
}

TEST(VelocityDisturbance, TheComplementaryFilterIsStableAtAnyTickAndCrossover) {
  // The fastest crossover the parameter table allows (0.05 s) at 10 Hz ticks and with a
  // 2 s stall: a biased accelerometer on a hovering vehicle still settles to no estimate.
  VelocityDisturbanceConfig config;
  config.accel_crossover_s = 0.05;
  for (double dt : {0.1, 1.0 / 30.0}) {
    VelocityDisturbance observer(config);
    double t = 0.0;
    for (int k = 0; k < 200; ++k) {
      t += (k == 100) ? 2.0 : dt;
      observer.add(t, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), 0.7, 0.1,
                   Eigen::Vector2d(0.2, -0.1));
      ASSERT_TRUE(observer.estimate().allFinite());
      ASSERT_LE(observer.estimate().norm(), config.limit + 1e-12);
    }
    EXPECT_LT(observer.estimate().norm(), 1e-3) << "tick " << dt;
    EXPECT_NEAR(observer.accelerationBias().x(), 0.2, 1e-3) << "tick " << dt;
  }
}

TEST(VelocityDisturbance, AGustIsFollowedFasterWithTheAccelerometer) {
  // A step of unrejected acceleration: the accelerometer's estimate reaches 90 % of the
  // disturbance before the velocity-only one does.
  const double tau = 0.8, dead = 0.1;
  const Eigen::Vector2d accel(0.2, 0.0);
  double reached[2] = {-1.0, -1.0};
  for (int with_accel = 0; with_accel < 2; ++with_accel) {
    LaggedVehicle vehicle{tau, dead, {}};
    VelocityDisturbance observer;
    for (int k = 0; k < 300; ++k) {
      const double t = k * kDt;
      const std::optional<Eigen::Vector2d> a =
          with_accel ? std::optional<Eigen::Vector2d>(vehicle.a) : std::nullopt;
      observer.add(t, Eigen::Vector2d::Zero(), vehicle.v, tau, dead, a);
      if (reached[with_accel] < 0.0 && observer.estimate().x() > 0.9 * tau * accel.x()) {
        reached[with_accel] = t - 1.0;
      }
      vehicle.step(Eigen::Vector2d::Zero(), t >= 1.0 ? accel : Eigen::Vector2d::Zero());
    }
    EXPECT_NEAR(observer.estimate().x(), tau * accel.x(), 2e-3) << "with_accel " << with_accel;
  }
  ASSERT_GT(reached[0], 0.0);
  ASSERT_GT(reached[1], 0.0);
  EXPECT_LT(reached[1], 0.6 * reached[0]) << reached[1] << " s vs " << reached[0] << " s";
}

TEST(VelocityDisturbance, AMissingOrBadAccelerationFallsBackToTheVelocityWithoutAJump) {
  const double tau = 0.7, dead = 0.1;
  LaggedVehicle vehicle{tau, dead, {}};
  VelocityDisturbance observer;
  const Eigen::Vector2d accel(0.15, 0.1);
  double worst_jump = 0.0;
  Eigen::Vector2d previous = Eigen::Vector2d::Zero();
  for (int k = 0; k < 600; ++k) {
    const double t = k * kDt;
    // Seconds 5-10 without the IMU, 12-13 with non-finite samples.
    std::optional<Eigen::Vector2d> a = vehicle.a;
    if (t >= 5.0 && t < 10.0) a.reset();
    if (t >= 12.0 && t < 13.0) a = Eigen::Vector2d(std::nan(""), 0.0);
    observer.add(t, Eigen::Vector2d::Zero(), vehicle.v, tau, dead, a);
    const bool expected = k > 1 && !(t >= 5.0 && t < 10.0) && !(t >= 12.0 && t < 13.0);
    if (t > 1.0) EXPECT_EQ(observer.fromAcceleration(), expected) << "t " << t;
    if (t > 4.0) worst_jump = std::max(worst_jump, (observer.estimate() - previous).norm());
    previous = observer.estimate();
    vehicle.step(Eigen::Vector2d::Zero(), accel);
  }
  // Steady: both sources agree, so a switch moves the estimate by less than a tick's
  // filtering does.
  EXPECT_LT(worst_jump, 0.01);
  EXPECT_NEAR(observer.estimate().x(), tau * accel.x(), 2e-3);
}

TEST(VelocityDisturbance, EstimateIsBoundedAndBadSamplesIgnored) {
  VelocityDisturbanceConfig config;
  config.limit = 0.3;
  VelocityDisturbance observer(config);
  const double nan = std::nan("");
  observer.add(0.0, {0.0, 0.0}, {0.0, 0.0}, 0.5, 0.1);
  for (int k = 1; k < 200; ++k) observer.add(k * kDt, {0.0, 0.0}, {3.0, 4.0}, 0.5, 0.1);
  EXPECT_NEAR(observer.estimate().norm(), 0.3, 1e-12);
  const Eigen::Vector2d before = observer.estimate();
  observer.add(100.0, {nan, 0.0}, {0.0, 0.0}, 0.5, 0.1);
  observer.add(101.0, {0.0, 0.0}, {0.0, nan}, 0.5, 0.1);
  observer.add(102.0, {0.0, 0.0}, {0.0, 0.0}, 0.0, 0.1);   // no model
  observer.add(103.0, {0.0, 0.0}, {0.0, 0.0}, 0.5, -1.0);  // no model
  observer.add(1.0, {0.0, 0.0}, {0.0, 0.0}, 0.5, 0.1);     // older than the last
  EXPECT_EQ(observer.estimate(), before);
  observer.reset();
  EXPECT_EQ(observer.estimate(), Eigen::Vector2d::Zero());
}

TEST(VelocityDisturbance, DisabledObserverEstimatesNothing) {
  VelocityDisturbanceConfig config;
  config.filter_tau_s = 0.0;
  VelocityDisturbance observer(config);
  for (int k = 0; k < 100; ++k) observer.add(k * kDt, {0.0, 0.0}, {1.0, 1.0}, 0.5, 0.1);
  EXPECT_EQ(observer.estimate(), Eigen::Vector2d::Zero());
}

}  // namespace
}  // namespace landing_fsm

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
