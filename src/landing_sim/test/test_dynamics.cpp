// Vehicle dynamics: first-order velocity lag, acceleration and speed limits, tilt
// from the thrust acceleration and its lag, wind rejection, free fall when disarmed.
#include <gtest/gtest.h>

#include <cmath>

#include "landing_sim/vehicle.h"

namespace landing_sim {
namespace {

constexpr double kDt = 0.005;

VehicleConfig stillAirConfig() {
  VehicleConfig c;
  c.tau_s = 0.3;
  c.max_accel = 100.0;  // no saturation unless a test sets it
  c.max_speed = 5.0;
  c.drag = 0.0;
  c.attitude_tau_s = 1e-6;  // thrust at once: these tests isolate the velocity loop
  return c;
}

VehicleCommand velocityCommand(double vx, double vy, double vz) {
  VehicleCommand c;
  c.velocity = Eigen::Vector3d(vx, vy, vz);
  return c;
}

TEST(Dynamics, StepResponseIsFirstOrderLag) {
  Vehicle v(stillAirConfig(), Eigen::Vector3d(0, 0, 5), 0.0);
  const VehicleCommand cmd = velocityCommand(1.0, -0.5, 0.2);
  for (int k = 1; k <= 400; ++k) {
    v.step(kDt, cmd, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    const double t = k * kDt;
    const double f = 1.0 - std::exp(-t / 0.3);
    ASSERT_NEAR(v.state().velocity.x(), 1.0 * f, 1e-9) << "t=" << t;
    ASSERT_NEAR(v.state().velocity.y(), -0.5 * f, 1e-9);
    ASSERT_NEAR(v.state().velocity.z(), 0.2 * f, 1e-9);
  }
  // 63 % of the step after one time constant.
  Vehicle w(stillAirConfig(), Eigen::Vector3d(0, 0, 5), 0.0);
  for (int k = 0; k < 60; ++k) w.step(kDt, cmd, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_NEAR(w.state().velocity.x(), 1.0 - std::exp(-1.0), 1e-6);
  // Position is the integral of the velocity: x(t) = v (t - tau (1 - e^-t/tau)).
  const double t = 60 * kDt;
  EXPECT_NEAR(w.state().position.x(), t - 0.3 * (1.0 - std::exp(-t / 0.3)), 2e-3);
}

TEST(Dynamics, AccelerationIsLimited) {
  VehicleConfig c = stillAirConfig();
  c.max_accel = 2.0;
  Vehicle v(c, Eigen::Vector3d(0, 0, 5), 0.0);
  const VehicleCommand cmd = velocityCommand(4.0, 3.0, 0.0);
  double max_a = 0.0;
  for (int k = 0; k < 200; ++k) {
    v.step(kDt, cmd, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    max_a = std::max(max_a, v.state().acceleration.norm());
  }
  EXPECT_NEAR(max_a, 2.0, 1e-9);
  // Saturated at the start: v grows linearly at max_accel along the command.
  Vehicle w(c, Eigen::Vector3d(0, 0, 5), 0.0);
  for (int k = 0; k < 50; ++k) w.step(kDt, cmd, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_NEAR(w.state().velocity.norm(), 2.0 * 50 * kDt, 1e-9);
  EXPECT_NEAR(w.state().velocity.y() / w.state().velocity.x(), 0.75, 1e-9);
}

TEST(Dynamics, SpeedIsLimited) {
  VehicleConfig c = stillAirConfig();
  c.max_speed = 1.5;
  Vehicle v(c, Eigen::Vector3d(0, 0, 5), 0.0);
  for (int k = 0; k < 2000; ++k) {
    v.step(kDt, velocityCommand(3.0, 4.0, -9.0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  }
  EXPECT_NEAR(v.state().velocity.head<2>().norm(), 1.5, 1e-6);
  EXPECT_NEAR(v.state().velocity.z(), -1.5, 1e-6);
}

TEST(Dynamics, TiltIsAtanOfHorizontalAccelerationOverG) {
  // Heading north-east so that both roll and pitch are exercised.
  const double yaw = 0.7;
  Vehicle v(stillAirConfig(), Eigen::Vector3d(0, 0, 5), yaw);
  const VehicleCommand cmd = velocityCommand(2.0, -1.0, 0.0);
  for (int k = 0; k < 100; ++k) {
    v.step(kDt, cmd, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    const VehicleState& s = v.state();
    const double fwd = std::cos(yaw) * s.acceleration.x() + std::sin(yaw) * s.acceleration.y();
    const double left = -std::sin(yaw) * s.acceleration.x() + std::cos(yaw) * s.acceleration.y();
    ASSERT_NEAR(s.pitch, std::atan2(fwd, kGravity), 1e-9);
    ASSERT_NEAR(s.roll, std::atan2(-left, std::hypot(fwd, kGravity)), 1e-9);
    // The body z axis points along the specific force.
    const Eigen::Vector3d zb = s.orientation() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d f = (s.acceleration + Eigen::Vector3d(0, 0, kGravity)).normalized();
    ASSERT_NEAR((zb - f).norm(), 0.0, 1e-9);
  }
  // Single-axis case: pure forward acceleration a gives pitch = atan(a / g).
  Vehicle w(stillAirConfig(), Eigen::Vector3d(0, 0, 5), 0.0);
  w.step(kDt, velocityCommand(1.0, 0.0, 0.0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_GT(w.state().acceleration.x(), 1.0);
  EXPECT_NEAR(w.state().pitch, std::atan(w.state().acceleration.x() / kGravity), 1e-12);
  EXPECT_NEAR(w.state().roll, 0.0, 1e-12);
}

TEST(Dynamics, TiltFollowsTheCommandWithTheAttitudeLag) {
  VehicleConfig c = stillAirConfig();
  c.attitude_tau_s = 0.05;
  Vehicle v(c, Eigen::Vector3d(0, 0, 5), 0.0);
  Vehicle instant(stillAirConfig(), Eigen::Vector3d(0, 0, 5), 0.0);
  const VehicleCommand cmd = velocityCommand(1.0, 0.0, 0.0);
  v.step(kDt, cmd, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  instant.step(kDt, cmd, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  // One step delivers 1 - e^(-dt/tau) of the commanded thrust, not all of it.
  const double share = 1.0 - std::exp(-kDt / 0.05);
  EXPECT_NEAR(v.state().acceleration.x(), share * instant.state().acceleration.x(), 1e-9);
  // The tilt is continuous: no step larger than that first one, and it stays along
  // the specific force.
  double previous = v.state().pitch, largest_change = std::abs(previous);
  for (int k = 0; k < 600; ++k) {
    v.step(kDt, cmd, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    const VehicleState& s = v.state();
    largest_change = std::max(largest_change, std::abs(s.pitch - previous));
    previous = s.pitch;
    const Eigen::Vector3d zb = s.orientation() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d f = (s.acceleration + Eigen::Vector3d(0, 0, kGravity)).normalized();
    ASSERT_NEAR((zb - f).norm(), 0.0, 1e-9);
  }
  EXPECT_NEAR(largest_change,
              std::abs(std::atan(share * instant.state().acceleration.x() / kGravity)), 1e-9);
  EXPECT_NEAR(v.state().velocity.x(), 1.0, 1e-3);  // the loop still settles, overdamped
}

TEST(Dynamics, SteadyWindIsRejectedWithALean) {
  VehicleConfig c = stillAirConfig();
  c.drag = 0.3;
  Vehicle v(c, Eigen::Vector3d(0, 0, 5), 0.0);
  const Eigen::Vector3d wind(3.0, 0.0, 0.0);
  double worst = 0.0;
  for (int k = 0; k < 6000; ++k) {
    v.step(kDt, velocityCommand(0, 0, 0), wind, Eigen::Vector3d::Zero());
    worst = std::max(worst, std::abs(v.state().velocity.x()));
  }
  EXPECT_GT(worst, 0.1);                           // the gust front pushed it
  EXPECT_NEAR(v.state().velocity.x(), 0.0, 1e-3);  // then the autopilot learned the wind
  // Holding still against the wind: thrust opposes drag, nose into the wind (west).
  EXPECT_NEAR(v.state().pitch, std::atan2(-0.3 * 3.0, kGravity), 1e-3);
}

TEST(Dynamics, TheAccelerometerReadsTheGustsPushAndGravityNotFreeFall) {
  VehicleConfig c = stillAirConfig();
  c.drag = 0.3;
  c.wind_reject_tau_s = 1.5;
  Vehicle v(c, Eigen::Vector3d(0, 0, 5), 0.4);
  // Hovering in still air: the specific force is g along body z.
  for (int k = 0; k < 200; ++k) {
    v.step(kDt, velocityCommand(0, 0, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  }
  EXPECT_LT((v.state().specificForce() - Eigen::Vector3d(0, 0, kGravity)).norm(), 1e-9);
  // A gust front: in ENU the specific force is the vehicle's acceleration plus g, its
  // horizontal part the push of the drag the autopilot has not yet countered.
  const Eigen::Vector3d gust(2.0, -1.0, 0.0);
  double pushed = 0.0;
  for (int k = 0; k < 200; ++k) {
    v.step(kDt, velocityCommand(0, 0, 0), gust, Eigen::Vector3d::Zero());
    const VehicleState& s = v.state();
    const Eigen::Vector3d world = s.orientation() * s.specificForce();
    ASSERT_LT((world - s.acceleration - Eigen::Vector3d(0, 0, kGravity)).norm(), 1e-9);
    pushed = std::max(pushed, world.head<2>().norm());
  }
  EXPECT_GT(pushed, 0.1);
  // Falling with the motors off, from rest: nothing but (zero) drag, the accelerometer
  // reads zero.
  Vehicle falling(stillAirConfig(), Eigen::Vector3d(0, 0, 5), 0.0);
  VehicleCommand off;
  off.motors_on = false;
  falling.step(kDt, off, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_LT(falling.state().specificForce().norm(), 1e-9);
}

TEST(Dynamics, VelocityBiasShiftsTrueVelocity) {
  Vehicle v(stillAirConfig(), Eigen::Vector3d(0, 0, 5), 0.0);
  for (int k = 0; k < 2000; ++k) {
    v.step(kDt, velocityCommand(0, 0, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d(0.05, 0, 0));
  }
  EXPECT_NEAR(v.state().velocity.x(), -0.05, 1e-6);
}

TEST(Dynamics, DisarmedVehicleFalls) {
  Vehicle v(stillAirConfig(), Eigen::Vector3d(0, 0, 5), 0.0);
  VehicleCommand off;
  off.motors_on = false;
  for (int k = 0; k < 100; ++k) v.step(kDt, off, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const double t = 100 * kDt;
  EXPECT_NEAR(v.state().velocity.z(), -kGravity * t, 1e-9);
  EXPECT_NEAR(v.state().position.z(), 5.0 - 0.5 * kGravity * t * t, 1e-9);
}

TEST(Dynamics, YawRateTracksCommandAndReportsBodyRate) {
  Vehicle v(stillAirConfig(), Eigen::Vector3d(0, 0, 5), 0.0);
  VehicleCommand cmd;
  cmd.yaw_rate = 0.5;
  for (int k = 0; k < 400; ++k) v.step(kDt, cmd, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_NEAR(v.state().yaw_rate, 0.5, 1e-3);
  EXPECT_NEAR(v.state().angular_velocity.z(), 0.5, 1e-3);
}

}  // namespace
}  // namespace landing_sim
