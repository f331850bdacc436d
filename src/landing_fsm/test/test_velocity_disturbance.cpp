// The velocity-disturbance observer on simulated vehicles: a first-order lag with dead
// time (the model VelocityResponse identifies) pushed by a gust its autopilot does not
// reject, with and without the observer in a position loop.
#include <gtest/gtest.h>

#include <cmath>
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

  void step(const Eigen::Vector2d& command, const Eigen::Vector2d& accel) {
    sent.push_back(command);
    const int delay = static_cast<int>(std::lround(dead / kDt));
    const int k = static_cast<int>(sent.size()) - 1;
    const Eigen::Vector2d applied = k >= delay ? sent[k - delay] : Eigen::Vector2d::Zero();
    const double a = std::exp(-kDt / tau);
    const Eigen::Vector2d target = applied + tau * accel;  // steady state of the lag
    p += v * kDt;
    v = target + a * (v - target);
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
double rmsPositionError(bool observe, double tau, double dead, double model_error = 1.0) {
  LaggedVehicle vehicle{tau, dead, {}};
  VelocityDisturbanceConfig config;
  config.limit = 5.0;  // the bound is tested apart
  // Faster than the default: this vehicle is exactly the model, so only the velocity
  // noise limits the observer's bandwidth.
  config.filter_tau_s = 0.2;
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
    observer.add(k * kDt, command, vehicle.v + 0.02 * Eigen::Vector2d(n(rng), n(rng)),
                 model_error * tau, model_error * dead);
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
