// Autopilot emulation: the OFFBOARD handshake, the setpoint-loss failsafe, arming.
#include <gtest/gtest.h>

#include "landing_sim/autopilot.h"

namespace landing_sim {
namespace {

const Eigen::Vector3d kHere(1.0, 2.0, 3.0);

// Streams setpoints at 20 Hz on [from, to).
void stream(Autopilot& ap, double from, double to, const Eigen::Vector3d& v) {
  for (double t = from; t < to - 1e-9; t += 0.05) ap.onSetpoint(t, v, 0.0);
}

TEST(Autopilot, StartsArmedHoldingPosition) {
  Autopilot ap(AutopilotConfig{}, 2.0, kHere);
  EXPECT_TRUE(ap.armed());
  EXPECT_EQ(ap.mode(), "POSCTL");
  const VehicleCommand c = ap.command(kHere + Eigen::Vector3d(0.5, 0, 0));
  EXPECT_TRUE(c.motors_on);
  EXPECT_NEAR(c.velocity.x(), -0.5, 1e-12);  // pulled back to the hold point
}

TEST(Autopilot, OffboardNeedsOneSecondOfSetpoints) {
  Autopilot ap(AutopilotConfig{}, 2.0, kHere);
  std::string why;
  EXPECT_TRUE(ap.requestMode(0.0, "OFFBOARD", false, kHere, &why));  // sent ...
  EXPECT_EQ(ap.mode(), "POSCTL");                                    // ... refused
  EXPECT_NE(why.find("setpoints"), std::string::npos);
  stream(ap, 0.0, 0.95, Eigen::Vector3d(0.3, 0, 0));
  ap.requestMode(0.9, "OFFBOARD", false, kHere, &why);
  EXPECT_EQ(ap.mode(), "POSCTL");
  stream(ap, 0.95, 1.05, Eigen::Vector3d(0.3, 0, 0));
  ap.requestMode(1.0, "OFFBOARD", false, kHere, &why);
  EXPECT_EQ(ap.mode(), "OFFBOARD") << why;
  EXPECT_NEAR(ap.command(kHere).velocity.x(), 0.3, 1e-12);
}

TEST(Autopilot, AGapRestartsTheStreamClock) {
  Autopilot ap(AutopilotConfig{}, 2.0, kHere);
  std::string why;
  stream(ap, 0.0, 1.0, Eigen::Vector3d::Zero());
  stream(ap, 1.7, 2.2, Eigen::Vector3d::Zero());  // 0.7 s gap > 0.5 s
  ap.requestMode(2.2, "OFFBOARD", false, kHere, &why);
  EXPECT_EQ(ap.mode(), "POSCTL");
  stream(ap, 2.2, 2.8, Eigen::Vector3d::Zero());
  ap.requestMode(2.75, "OFFBOARD", false, kHere, &why);
  EXPECT_EQ(ap.mode(), "OFFBOARD");
}

TEST(Autopilot, LeavesOffboardAndHoldsWhenSetpointsStop) {
  Autopilot ap(AutopilotConfig{}, 2.0, kHere);
  std::string why;
  stream(ap, 0.0, 1.5, Eigen::Vector3d(1.0, 0, 0));
  ap.requestMode(1.45, "OFFBOARD", false, kHere, &why);
  ASSERT_EQ(ap.mode(), "OFFBOARD");
  ap.takeEvents();
  const double last = 1.45;
  const Eigen::Vector3d there(4.0, 2.0, 3.0);
  ap.update(last + 0.45, there);
  EXPECT_EQ(ap.mode(), "OFFBOARD");
  ap.update(last + 0.55, there);
  EXPECT_EQ(ap.mode(), "AUTO.LOITER");
  const VehicleCommand c = ap.command(there);
  EXPECT_NEAR(c.velocity.norm(), 0.0, 1e-12);  // holds where it was
  const auto events = ap.takeEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NE(events[0].text.find("OFFBOARD -> AUTO.LOITER"), std::string::npos);
}

TEST(Autopilot, RejectFaultAndUnknownModes) {
  Autopilot ap(AutopilotConfig{}, 2.0, kHere);
  std::string why;
  stream(ap, 0.0, 2.0, Eigen::Vector3d::Zero());
  ap.requestMode(1.9, "OFFBOARD", true, kHere, &why);
  EXPECT_EQ(ap.mode(), "POSCTL");
  EXPECT_NE(why.find("offboard_reject"), std::string::npos);
  EXPECT_FALSE(ap.requestMode(1.9, "STABILIZED_TYPO", false, kHere, &why));
  EXPECT_TRUE(ap.requestMode(1.9, "AUTO.LAND", false, kHere, &why));
  EXPECT_EQ(ap.mode(), "AUTO.LAND");
  EXPECT_NEAR(ap.command(kHere).velocity.z(), -AutopilotConfig{}.land_speed, 1e-12);
}

TEST(Autopilot, ArmingRules) {
  Autopilot ap(AutopilotConfig{}, 2.0, kHere);
  std::string why;
  EXPECT_TRUE(ap.requestArming(1.0, false, true, &why));  // disarm in the air: accepted
  EXPECT_FALSE(ap.armed());
  EXPECT_FALSE(ap.command(kHere).motors_on);
  EXPECT_FALSE(ap.requestArming(1.1, true, true, &why));  // re-arm in the air: refused
  EXPECT_FALSE(ap.armed());
  EXPECT_TRUE(ap.requestArming(5.0, true, false, &why));  // on the ground: fine
  EXPECT_TRUE(ap.armed());
}

TEST(Autopilot, AutoLandDisarmsAtTouchdown) {
  Autopilot ap(AutopilotConfig{}, 2.0, kHere);
  std::string why;
  ap.requestMode(0.0, "AUTO.LAND", false, kHere, &why);
  ap.onTouchdown(3.0);
  EXPECT_FALSE(ap.armed());
}

}  // namespace
}  // namespace landing_sim
