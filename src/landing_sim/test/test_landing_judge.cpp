// Touchdown detection and the LandingResult computation.
#include <gtest/gtest.h>

#include <cmath>

#include "landing_sim/landing_judge.h"
#include "landing_sim/simulation.h"

namespace landing_sim {
namespace {

Scenario padScenario() {
  Scenario s;
  s.duration_s = 30.0;
  s.platform.motion = PlatformMotionKind::kStatic;
  s.platform.start = Eigen::Vector2d(2.0, 1.0);
  s.platform.heading_deg = 90.0;  // pad x = world y
  s.platform.height = 0.5;
  s.platform.size = 1.0;
  s.vehicle.gear_height = 0.1;
  s.vehicle.max_touchdown_speed = 1.0;
  return s;
}

VehicleState at(double x, double y, double z, double vz) {
  VehicleState v;
  v.position = Eigen::Vector3d(x, y, z);
  v.velocity = Eigen::Vector3d(0, 0, vz);
  return v;
}

TEST(LandingJudge, ContactOnThePadWithErrorInPadFrame) {
  const Scenario s = padScenario();
  const PadState pad = PlatformMotion(s.platform).at(0.0);
  LandingJudge j(s);
  EXPECT_FALSE(j.update(1.0, at(2.1, 1.2, 0.61, -0.4), false, pad));  // gear 1 cm above
  EXPECT_TRUE(j.update(1.005, at(2.1, 1.2, 0.599, -0.4), false, pad));
  ASSERT_TRUE(j.finished());  // already disarmed
  const LandingOutcome& o = j.outcome();
  EXPECT_TRUE(o.success) << o.reason;
  EXPECT_EQ(o.reason, "landed");
  // World offset (0.1, 0.2); pad x = world y, pad y = -world x.
  EXPECT_NEAR(o.error_x, 0.2, 1e-9);
  EXPECT_NEAR(o.error_y, -0.1, 1e-9);
  EXPECT_NEAR(o.touchdown_speed, 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(o.flight_time, 1.005);
}

TEST(LandingJudge, WaitsForDisarmThenFailsIfStillArmed) {
  const Scenario s = padScenario();
  const PadState pad = PlatformMotion(s.platform).at(0.0);
  LandingJudge armed_judge(s);
  EXPECT_TRUE(armed_judge.update(2.0, at(2.0, 1.0, 0.6, -0.3), true, pad));
  EXPECT_FALSE(armed_judge.finished());
  armed_judge.update(2.5, at(2.0, 1.0, 0.6, 0.0), true, pad);
  EXPECT_FALSE(armed_judge.finished());
  armed_judge.update(2.0 + LandingJudge::kDisarmGraceS, at(2.0, 1.0, 0.6, 0.0), true, pad);
  ASSERT_TRUE(armed_judge.finished());
  EXPECT_FALSE(armed_judge.outcome().success);
  EXPECT_NE(armed_judge.outcome().reason.find("still armed"), std::string::npos);

  LandingJudge late_disarm(s);
  late_disarm.update(2.0, at(2.0, 1.0, 0.6, -0.3), true, pad);
  late_disarm.update(2.4, at(2.0, 1.0, 0.6, 0.0), false, pad);
  ASSERT_TRUE(late_disarm.finished());
  EXPECT_TRUE(late_disarm.outcome().success) << late_disarm.outcome().reason;
  EXPECT_DOUBLE_EQ(late_disarm.outcome().flight_time, 2.0);  // contact time, not disarm
}

TEST(LandingJudge, TooFastAndMissedThePad) {
  const Scenario s = padScenario();
  const PadState pad = PlatformMotion(s.platform).at(0.0);
  LandingJudge fast(s);
  fast.update(1.0, at(2.0, 1.0, 0.55, -1.5), false, pad);
  ASSERT_TRUE(fast.finished());
  EXPECT_FALSE(fast.outcome().success);
  EXPECT_NE(fast.outcome().reason.find("too fast"), std::string::npos);

  // Beside the pad the surface is the ground, 0.5 m lower.
  LandingJudge missed(s);
  EXPECT_FALSE(missed.update(1.0, at(3.0, 1.0, 0.55, -0.3), false, pad));
  EXPECT_TRUE(missed.update(2.0, at(3.0, 1.0, 0.09, -0.3), false, pad));
  EXPECT_FALSE(missed.outcome().success);
  EXPECT_NE(missed.outcome().reason.find("missed the pad"), std::string::npos);
  EXPECT_NEAR(missed.outcome().error_y, -1.0, 1e-9);
}

TEST(LandingJudge, TimeoutIsAFailureWithReason) {
  const Scenario s = padScenario();
  const PadState pad = PlatformMotion(s.platform).at(0.0);
  LandingJudge j(s);
  j.update(29.99, at(2.0, 1.0, 3.0, 0.0), true, pad);
  EXPECT_FALSE(j.finished());
  j.update(30.0, at(2.0, 1.0, 3.0, 0.0), true, pad);
  ASSERT_TRUE(j.finished());
  EXPECT_FALSE(j.outcome().success);
  EXPECT_EQ(j.outcome().reason, "timeout after 30 s");
  EXPECT_TRUE(std::isnan(j.outcome().touchdown_speed));
}

TEST(LandingJudge, VehicleRidesAMovingPadAfterContact) {
  Scenario s = padScenario();
  s.platform.motion = PlatformMotionKind::kLine;
  s.platform.speed = 0.5;
  const PlatformMotion motion(s.platform);
  LandingJudge j(s);
  ASSERT_TRUE(j.update(1.0, at(2.0, 1.5, 0.6, -0.3), true, motion.at(1.0)));
  const Eigen::Vector3d later = j.restingPosition(motion.at(1.6));
  EXPECT_NEAR((later - Eigen::Vector3d(2.0, 1.8, 0.6)).norm(), 0.0, 1e-9);
}

TEST(Simulation, DisarmInTheAirFallsAndIsJudged) {
  Scenario s = padScenario();
  s.vehicle.start = Eigen::Vector3d(2.05, 1.0, 2.0);
  s.autopilot.drift_std = 0.0;
  Simulation sim(s, 200.0);
  std::string why;
  ASSERT_TRUE(sim.requestArming(false, &why));
  while (!sim.finished()) sim.step();
  const LandingOutcome& o = sim.outcome();
  EXPECT_FALSE(o.success);  // 1.4 m free fall: too fast
  EXPECT_NE(o.reason.find("too fast"), std::string::npos);
  // Drag (0.3 /s) takes a few percent off the vacuum speed of a 1.4 m fall.
  const double vacuum = std::sqrt(2 * kGravity * 1.4);
  EXPECT_LT(o.touchdown_speed, vacuum);
  EXPECT_GT(o.touchdown_speed, 0.9 * vacuum);
  EXPECT_NEAR(o.error_y, -0.05, 1e-6);
}

}  // namespace
}  // namespace landing_sim
