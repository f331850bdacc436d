// Pid: the paper's eq. 22 plus anti-windup, derivative on the measurement with a
// low-pass, output limit and feed-forward.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "landing_fsm/pid.h"

namespace landing_fsm {
namespace {

PidGains gains(double kp, double ki, double kd, double i_limit = 10.0, double limit = 100.0,
               double tau = 0.0) {
  return PidGains{kp, ki, kd, i_limit, limit, tau};
}

TEST(Pid, ProportionalAndIntegralFollowEq22) {
  Pid pid(gains(2.0, 0.5, 0.0));
  // e = 1 m for 10 steps of 0.1 s: u = Kp e + Ki sum(e dt).
  double u = 0.0;
  for (int k = 0; k < 10; ++k) u = pid.update(1.0, 0.0, 0.1);
  EXPECT_NEAR(u, 2.0 + 0.5 * 1.0, 1e-12);
  EXPECT_NEAR(pid.integralTerm(), 0.5, 1e-12);
}

TEST(Pid, OutputIsSaturated) {
  Pid pid(gains(10.0, 0.0, 0.0, 0.0, 1.5));
  EXPECT_DOUBLE_EQ(pid.update(5.0, 0.0, 0.05), 1.5);
  EXPECT_DOUBLE_EQ(pid.update(-5.0, 0.0, 0.05), -1.5);
}

TEST(Pid, IntegralIsClampedAndDoesNotWindUpWhileSaturated) {
  Pid pid(gains(1.0, 1.0, 0.0, 0.4, 1.0));
  // Saturated by the P term alone: the integral must not grow.
  for (int k = 0; k < 100; ++k) pid.update(3.0, 0.0, 0.1);
  EXPECT_DOUBLE_EQ(pid.integralTerm(), 0.0);
  // Below saturation it integrates but never beyond its clamp.
  Pid small(gains(0.1, 1.0, 0.0, 0.4, 1.0));
  for (int k = 0; k < 100; ++k) small.update(1.0, 0.0, 0.1);
  EXPECT_DOUBLE_EQ(small.integralTerm(), 0.4);
}

TEST(Pid, IntegratesOnlyInsideTheZone) {
  PidGains g = gains(0.0, 1.0, 0.0);
  g.integral_zone = 0.2;
  Pid pid(g);
  for (int k = 0; k < 10; ++k) pid.update(0.5, 0.0, 0.1);  // approach: outside the zone
  EXPECT_DOUBLE_EQ(pid.integralTerm(), 0.0);
  for (int k = 0; k < 10; ++k) pid.update(0.1, 0.0, 0.1);
  EXPECT_NEAR(pid.integralTerm(), 0.1, 1e-12);
}

TEST(Pid, RecoversAtOnceWhenTheErrorReverses) {
  // Without anti-windup 10 s of saturation would leave a 10 m/s integral that holds
  // the output at the limit long after the error changed sign.
  Pid pid(gains(0.5, 1.0, 0.0, 5.0, 1.0));
  for (int k = 0; k < 100; ++k) pid.update(4.0, 0.0, 0.1);
  const double u = pid.update(-0.5, 0.0, 0.1);
  EXPECT_LT(u, 0.5);
}

TEST(Pid, DerivativeActsOnTheMeasurementOnly) {
  Pid pid(gains(0.0, 0.0, 1.0));
  pid.update(0.0, 0.0, 0.1);
  // A setpoint step (e.g. a new hover height) gives no derivative kick.
  EXPECT_DOUBLE_EQ(pid.update(2.0, 0.0, 0.1), 0.0);
  // The measurement moving up by 0.1 m in 0.1 s: D = -Kd * 1 m/s.
  EXPECT_NEAR(pid.update(2.0, 0.1, 0.1), -1.0, 1e-12);
}

TEST(Pid, DerivativeIsLowPassed) {
  Pid pid(gains(0.0, 0.0, 1.0, 0.0, 100.0, 0.3));
  pid.update(0.0, 0.0, 0.1);
  // alpha = dt / (tau + dt) = 0.25 of the raw -1 m/s on the first step ...
  EXPECT_NEAR(pid.update(0.0, 0.1, 0.1), -0.25, 1e-12);
  // ... converging to the raw value while the measurement keeps moving.
  double u = 0.0;
  for (int k = 2; k < 60; ++k) u = pid.update(0.0, 0.1 * k, 0.1);
  EXPECT_NEAR(u, -1.0, 1e-3);
}

TEST(Pid, FeedforwardIsAddedInsideTheLimit) {
  Pid pid(gains(1.0, 0.0, 0.0, 0.0, 1.0));
  EXPECT_NEAR(pid.update(0.2, 0.0, 0.1, 0.3), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(pid.update(0.2, 0.0, 0.1, 5.0), 1.0);
}

TEST(Pid, BadInputKeepsTheState) {
  Pid pid(gains(1.0, 1.0, 0.0));
  const double u = pid.update(1.0, 0.0, 0.1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_DOUBLE_EQ(pid.update(nan, 0.0, 0.1), u);
  EXPECT_DOUBLE_EQ(pid.update(1.0, nan, 0.1), u);
  EXPECT_DOUBLE_EQ(pid.update(1.0, 0.0, 0.0), u);
  EXPECT_DOUBLE_EQ(pid.update(1.0, 0.0, -1.0), u);
  EXPECT_DOUBLE_EQ(pid.integralTerm(), 0.1);
}

TEST(Pid, ResetClearsMemory) {
  Pid pid(gains(0.0, 1.0, 1.0));
  pid.update(1.0, 0.0, 0.1);
  pid.update(1.0, 0.5, 0.1);
  pid.reset();
  EXPECT_DOUBLE_EQ(pid.integralTerm(), 0.0);
  // First update after a reset has no derivative (no previous measurement).
  EXPECT_NEAR(pid.update(0.0, 3.0, 0.1), -0.3, 1e-12);
}

}  // namespace
}  // namespace landing_fsm

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
