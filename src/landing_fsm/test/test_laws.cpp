// Tracking laws (PID, ViSP PBVS), feed-forward and the command limiter.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "landing_fsm/command_limiter.h"
#include "landing_fsm/pid_law.h"
#include "landing_fsm/visp_pbvs_law.h"

namespace landing_fsm {
namespace {

// Closed loop on a pad moving at `speed` m/s along x: a first-order vehicle (tau
// 0.3 s) follows the command at 30 Hz for 20 s; returns the final |lag| in m.
double trackingLag(ServoLaw* law, double speed, double feedforward_gain) {
  const double dt = 1.0 / 30.0, tau = 0.3;
  double pad = 0.0, vehicle = -0.5, velocity = 0.0;
  for (int k = 0; k < 600; ++k) {
    const Eigen::Vector3d setpoint(0.0, 0.0, 2.0);
    const Eigen::Vector3d measurement(vehicle - pad, 0.0, 2.0);
    const Eigen::Vector3d ff(feedforward_gain * speed, 0.0, 0.0);
    const Eigen::Vector3d u = law->update(setpoint, measurement, ff, dt);
    velocity += (u.x() - velocity) * dt / tau;
    vehicle += velocity * dt;
    pad += speed * dt;
  }
  return std::abs(vehicle - pad);
}

Params pOnly() {
  Params p;
  p.pid_xy = PidGains{1.2, 0.0, 0.0, 0.0, 2.5, 0.0};
  return p;
}

TEST(PidLaw, FeedforwardRemovesTheLagOnAMovingPad) {
  PidLaw with(pOnly()), without(pOnly());
  const double lag_ff = trackingLag(&with, 1.5, 1.0);
  const double lag_no_ff = trackingLag(&without, 1.5, 0.0);
  // P alone lags by v / Kp = 1.25 m on a 1.5 m/s pad; feed-forward cancels it.
  EXPECT_NEAR(lag_no_ff, 1.5 / 1.2, 0.01);
  EXPECT_LT(lag_ff, 1e-3);
}

TEST(PidLaw, IntegralAloneAlsoConvergesButFeedforwardIsFaster) {
  Params p = pOnly();
  p.pid_xy.ki = 0.3;
  p.pid_xy.integral_limit = 2.0;
  PidLaw law(p);
  EXPECT_LT(trackingLag(&law, 0.3, 0.0), 0.05);
}

TEST(PidLaw, AxesAreIndependentAndZUsesItsOwnGains) {
  Params p = pOnly();
  p.pid_z = PidGains{0.5, 0.0, 0.0, 0.0, 1.0, 0.0};
  PidLaw law(p);
  const Eigen::Vector3d u = law.update(Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(-0.1, 0.2, 1.0),
                                       Eigen::Vector3d::Zero(), 0.1);
  EXPECT_NEAR(u.x(), 0.12, 1e-12);
  EXPECT_NEAR(u.y(), -0.24, 1e-12);
  EXPECT_NEAR(u.z(), 0.5, 1e-12);
}

TEST(VispPbvsLaw, DrivesTowardsTheGoalWithTheAdaptiveGain) {
  Params p;
  p.pbvs_gain_zero = 2.0;
  p.pbvs_gain_inf = 0.5;
  p.pbvs_gain_slope = 10.0;
  VispPbvsLaw law(p);
  // Small error: lambda ~ lambda(0) = 2; vehicle 1 cm east of its goal -> west.
  Eigen::Vector3d u = law.update(Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(0.01, 0, 2),
                                 Eigen::Vector3d::Zero(), 0.1);
  const double lambda_small = 0.5 + 1.5 * std::exp(-10.0 / 1.5 * 0.01);
  EXPECT_NEAR(u.x(), -lambda_small * 0.01, 1e-9);
  EXPECT_NEAR(u.y(), 0.0, 1e-12);
  EXPECT_NEAR(u.z(), 0.0, 1e-12);
  // Large error: lambda -> lambda(inf); 1 m too low -> climb, within the z limit.
  u = law.update(Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(0, 0, 1.0), Eigen::Vector3d::Zero(),
                 0.1);
  const double lambda_large = 0.5 + 1.5 * std::exp(-10.0 / 1.5 * 1.0);
  EXPECT_NEAR(u.z(), lambda_large * 1.0, 1e-9);
}

TEST(VispPbvsLaw, AddsFeedforwardAndKeepsTheLimits) {
  Params p;
  p.pid_xy.output_limit = 1.0;
  VispPbvsLaw law(p);
  Eigen::Vector3d u = law.update(Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(0, 0, 2),
                                 Eigen::Vector3d(0.3, -0.2, 0), 0.1);
  EXPECT_NEAR(u.x(), 0.3, 1e-12);
  EXPECT_NEAR(u.y(), -0.2, 1e-12);
  u = law.update(Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(-50, 0, 2), Eigen::Vector3d::Zero(),
                 0.1);
  EXPECT_DOUBLE_EQ(u.x(), 1.0);
  // And tracks a 1.5 m/s pad with feed-forward like the PID does.
  VispPbvsLaw tracker{Params()};
  EXPECT_LT(trackingLag(&tracker, 1.5, 1.0), 1e-3);
}

TEST(VispPbvsLaw, NonFiniteInputGivesZero) {
  VispPbvsLaw law{Params()};
  const Eigen::Vector3d u = law.update(Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(NAN, 0, 2),
                                       Eigen::Vector3d::Zero(), 0.1);
  EXPECT_TRUE(u.isZero());
}

TEST(CommandLimiter, SaturatesHorizontalNormAndVerticalSeparately) {
  Params p;
  p.max_horizontal_speed = 2.0;
  p.max_up_speed = 0.5;
  p.max_down_speed = 0.8;
  CommandLimiter limiter;
  limiter.setParams(p);
  Eigen::Vector3d u = limiter.saturate(Eigen::Vector3d(3.0, 4.0, 2.0));
  EXPECT_NEAR(u.head<2>().norm(), 2.0, 1e-12);
  EXPECT_NEAR(u.x() / u.y(), 0.75, 1e-12);  // direction kept
  EXPECT_DOUBLE_EQ(u.z(), 0.5);
  EXPECT_DOUBLE_EQ(limiter.saturate(Eigen::Vector3d(0, 0, -3)).z(), -0.8);
  EXPECT_TRUE(limiter.saturate(Eigen::Vector3d(NAN, 0, 0)).isZero());
}

TEST(CommandLimiter, LimitsTheAcceleration) {
  Params p;
  p.max_accel = 2.0;
  CommandLimiter limiter;
  limiter.setParams(p);
  Eigen::Vector3d u = limiter.limit(Eigen::Vector3d(1.0, 0, 0), 0.1);
  EXPECT_NEAR(u.x(), 0.2, 1e-12);
  for (int k = 0; k < 4; ++k) u = limiter.limit(Eigen::Vector3d(1.0, 0, 0), 0.1);
  EXPECT_NEAR(u.x(), 1.0, 1e-12);
  u = limiter.limit(Eigen::Vector3d(1.0, 0, 0), 0.1);
  EXPECT_NEAR(u.x(), 1.0, 1e-12);
}

// A limit lowered live (dynamic_reconfigure) holds from the next command on, even
// though the slew limit alone would take a while to get there.
TEST(CommandLimiter, ALoweredLimitActsAtOnce) {
  Params p;
  p.max_horizontal_speed = 2.5;
  p.max_down_speed = 1.0;
  p.max_accel = 1.0;
  CommandLimiter limiter;
  limiter.setParams(p);
  Eigen::Vector3d u;
  for (int k = 0; k < 200; ++k) u = limiter.limit(Eigen::Vector3d(3.0, 0.0, -2.0), 0.05);
  ASSERT_NEAR(u.x(), 2.5, 1e-12);
  ASSERT_NEAR(u.z(), -1.0, 1e-12);
  p.max_horizontal_speed = 1.0;
  p.max_down_speed = 0.5;
  limiter.setParams(p);
  u = limiter.limit(Eigen::Vector3d(3.0, 0.0, -2.0), 0.05);
  EXPECT_NEAR(u.x(), 1.0, 1e-12);
  EXPECT_NEAR(u.z(), -0.5, 1e-12);
  // Slowing down further is slew-limited as before.
  u = limiter.limit(Eigen::Vector3d::Zero(), 0.05);
  EXPECT_NEAR(u.norm(), std::hypot(1.0, 0.5) - 0.05, 1e-12);
}

}  // namespace
}  // namespace landing_fsm

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
