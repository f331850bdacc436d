// The online identification of the vehicle's velocity response (first-order lag plus
// dead time) on simulated vehicles with known tau and dead time, with the measurement
// noise of a real velocity estimate, and without the excitation it needs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "landing_fsm/velocity_response.h"

namespace landing_fsm {
namespace {

constexpr double kDt = 1.0 / 30.0;  // s, landing_fsm's control rate

// Feeds `seconds` of a vehicle with lag `tau` and `dead` time answering setpoints that
// change every 2 s (a landing's approach and corrections), velocity noise `noise`.
VelocityResponseEstimate identify(double tau, double dead, double noise, double seconds,
                                  double step_size = 1.0) {
  VelocityResponse response;
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, noise);
  std::uniform_real_distribution<double> u(-step_size, step_size);
  Eigen::Vector2d v = Eigen::Vector2d::Zero(), command = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> sent;  // setpoints per tick, for the dead time
  const int delay = static_cast<int>(std::lround(dead / kDt));
  for (int k = 0; k * kDt < seconds; ++k) {
    if (k % 60 == 0) command = Eigen::Vector2d(u(rng), u(rng));
    sent.push_back(command);
    const Eigen::Vector2d measured = v + Eigen::Vector2d(n(rng), n(rng));
    response.add(k * kDt, command, measured);
    const Eigen::Vector2d applied =
        k >= delay ? sent[k - delay] : Eigen::Vector2d(Eigen::Vector2d::Zero());
    const double a = std::exp(-kDt / tau);
    v = a * v + (1.0 - a) * applied;
  }
  return response.estimate();
}

TEST(VelocityResponse, IdentifiesTheLagAndDeadTimeOfFastAndSlowVehicles) {
  // The simulator's default vehicle, and PX4 through mavros (63 % in 0.9-1.0 s).
  for (double tau : {0.3, 0.6, 0.9}) {
    for (double dead : {0.0, 0.1, 0.2}) {
      const VelocityResponseEstimate e = identify(tau, dead, 0.02, 20.0);
      ASSERT_TRUE(e.valid) << "tau " << tau << " dead " << dead;
      EXPECT_NEAR(e.tau, tau, 0.06) << "dead " << dead;
      EXPECT_NEAR(e.dead_time, dead, 0.04) << "tau " << tau;
      EXPECT_GT(e.explained, 0.9);
    }
  }
}

TEST(VelocityResponse, NeedsExcitationAndTime) {
  // Hovering on a constant setpoint tells nothing about the lag.
  EXPECT_FALSE(identify(0.5, 0.1, 0.02, 20.0, 0.0).valid);
  // Less than min_span_s of samples.
  EXPECT_FALSE(identify(0.5, 0.1, 0.02, 4.0).valid);
  // Noise far above the motion: the model explains too little.
  EXPECT_FALSE(identify(0.5, 0.1, 1.0, 20.0, 0.2).valid);
}

TEST(VelocityResponse, IgnoresNonFiniteAndOutOfOrderSamples) {
  VelocityResponse response;
  const double nan = std::nan("");
  response.add(0.0, {nan, 0.0}, {0.0, 0.0});
  response.add(1.0, {0.0, 0.0}, {0.0, 0.0});
  response.add(0.5, {1.0, 0.0}, {0.0, 0.0});  // older than the last: ignored
  response.add(nan, {1.0, 0.0}, {0.0, 0.0});
  EXPECT_FALSE(response.estimate().valid);
}

}  // namespace
}  // namespace landing_fsm

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
