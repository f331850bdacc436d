// The assembled world: pad trajectories, sensor epoch rates, determinism per seed,
// a scripted landing through the autopilot handshake, the camera's latency and faults.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "landing_sim/camera_sensor.h"
#include "landing_sim/simulation.h"

namespace landing_sim {
namespace {

TEST(PlatformMotion, LineCircleSine) {
  PlatformConfig c;
  c.start = Eigen::Vector2d(1.0, 2.0);
  c.heading_deg = 90.0;
  c.speed = 0.5;
  c.height = 0.3;
  c.motion = PlatformMotionKind::kLine;
  PadState p = PlatformMotion(c).at(4.0);
  EXPECT_NEAR((p.position - Eigen::Vector3d(1.0, 4.0, 0.3)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(p.yaw, M_PI / 2, 1e-12);

  c.motion = PlatformMotionKind::kCircle;
  c.radius = 10.0;
  const PlatformMotion circle(c);
  EXPECT_NEAR((circle.at(0.0).position.head<2>() - c.start).norm(), 0.0, 1e-12);
  EXPECT_NEAR(circle.at(0.0).velocity.x(), 0.0, 1e-12);  // heading north at the start
  EXPECT_NEAR(circle.at(0.0).velocity.y(), 0.5, 1e-12);
  const double half_turn = M_PI * 10.0 / 0.5;
  EXPECT_NEAR((circle.at(half_turn).position.head<2>() - Eigen::Vector2d(-19.0, 2.0)).norm(), 0.0,
              1e-9);  // centre is 10 m to the left (west)
  for (double t : {3.0, 17.0, 40.0}) {
    const PadState s = circle.at(t);
    const Eigen::Vector3d numeric =
        (circle.at(t + 1e-6).position - circle.at(t - 1e-6).position) / 2e-6;
    EXPECT_NEAR((numeric - s.velocity).norm(), 0.0, 1e-6);
    EXPECT_NEAR(s.velocity.norm(), 0.5, 1e-9);
  }

  c.motion = PlatformMotionKind::kSine;
  c.amplitude = 2.0;
  c.period_s = 8.0;
  const PadState q = PlatformMotion(c).at(2.0);  // quarter period: full sway to the left (west)
  EXPECT_NEAR((q.position - Eigen::Vector3d(-1.0, 3.0, 0.3)).norm(), 0.0, 1e-9);
}

Scenario quietScenario() {
  Scenario s;
  s.duration_s = 40.0;
  s.vehicle.start = Eigen::Vector3d(1.0, -0.5, 2.0);
  s.platform.motion = PlatformMotionKind::kStatic;
  s.platform.start = Eigen::Vector2d(0.0, 0.0);
  return s;
}

TEST(Simulation, SensorEpochsFollowTheirRates) {
  Simulation sim(quietScenario(), 200.0);
  int uwb = 0, cam = 0, rf = 0;
  for (int k = 0; k < 2000; ++k) {  // 10 s
    sim.step();
    uwb += sim.takeUwbEpoch().has_value();
    cam += sim.takeCameraCapture().has_value();
    rf += sim.takeRangefinder().has_value();
  }
  EXPECT_EQ(uwb, 100);
  EXPECT_EQ(cam, 80);
  EXPECT_EQ(rf, 200);
  EXPECT_NEAR(sim.time(), 10.0, 1e-12);
  EXPECT_THROW(Simulation(quietScenario(), 5.0), std::invalid_argument);
}

// Flies the vehicle with a P controller on its own (drifting) local estimate, the
// way a stack would: stream, request OFFBOARD, go to target, descend, disarm.
LandingOutcome flyTo(const Scenario& s, const Eigen::Vector2d& target_world) {
  Simulation sim(s, 200.0);
  const Eigen::Vector3d origin = s.vehicle.start;
  std::string why;
  int k = 0;
  while (!sim.finished()) {
    if (k % 7 == 0) {  // ~30 Hz setpoints
      const Eigen::Vector3d p = sim.estimator().position() + origin;
      Eigen::Vector3d v;
      v.head<2>() = 1.0 * (target_world - p.head<2>());
      const bool over = (target_world - p.head<2>()).norm() < 0.03;
      v.z() = over ? -0.4 : 0.0;
      sim.onSetpoint(v, 0.0);
      if (sim.time() > 1.2 && sim.autopilot().mode() != "OFFBOARD")
        sim.requestMode("OFFBOARD", &why);
      const auto r = sim.takeRangefinder();
      // Disarm once resting on the pad, so that the contact is made at the descent rate.
      if (r && r->range && *r->range < s.vehicle.gear_height + 0.005)
        sim.requestArming(false, &why);
    }
    sim.step();
    ++k;
  }
  return sim.outcome();
}

TEST(Simulation, ScriptedLandingReportsTheErrorItFlewTo) {
  Scenario s = quietScenario();
  s.autopilot.drift_std = 0.0;
  const LandingOutcome o = flyTo(s, Eigen::Vector2d(0.12, -0.07));
  EXPECT_TRUE(o.success) << o.reason;
  EXPECT_NEAR(o.error_x, 0.12, 0.03);
  EXPECT_NEAR(o.error_y, -0.07, 0.03);
  EXPECT_LT(o.touchdown_speed, 0.6);
  EXPECT_GT(o.flight_time, 3.0);
}

TEST(Simulation, SameSeedSameTrialDifferentSeedDifferentDrift) {
  Scenario s = quietScenario();
  s.autopilot.drift_std = 0.05;
  s.wind.gust_std = 0.5;
  const LandingOutcome a = flyTo(s, Eigen::Vector2d(0.0, 0.0));
  const LandingOutcome b = flyTo(s, Eigen::Vector2d(0.0, 0.0));
  s.seed = 2;
  const LandingOutcome c = flyTo(s, Eigen::Vector2d(0.0, 0.0));
  EXPECT_DOUBLE_EQ(a.error_x, b.error_x);
  EXPECT_DOUBLE_EQ(a.error_y, b.error_y);
  EXPECT_DOUBLE_EQ(a.flight_time, b.flight_time);
  EXPECT_NE(a.error_x, c.error_x);
}

TEST(Simulation, SetpointLossFailsafeHoldsAndOffboardRejectFault) {
  Scenario s = quietScenario();
  s.autopilot.drift_std = 0.0;
  Fault reject;
  reject.kind = FaultKind::kOffboardReject;
  reject.at_s = 0.0;
  reject.duration_s = 2.0;
  s.faults = {reject};
  Simulation sim(s, 200.0);
  std::string why;
  const Eigen::Vector3d east(1.0, 0.0, 0.0);
  auto run = [&](double until, bool stream) {
    for (int k = 0; sim.time() < until - 1e-9; ++k) {
      if (stream && k % 7 == 0) sim.onSetpoint(east, 0.0);
      sim.step();
    }
  };
  run(1.5, true);
  sim.requestMode("OFFBOARD", &why);  // streamed long enough, but the fault refuses it
  EXPECT_EQ(sim.autopilot().mode(), "POSCTL");
  EXPECT_NE(why.find("offboard_reject"), std::string::npos);
  run(2.1, true);
  sim.requestMode("OFFBOARD", &why);
  ASSERT_EQ(sim.autopilot().mode(), "OFFBOARD") << why;
  run(4.0, true);
  EXPECT_NEAR(sim.vehicle().velocity.x(), 1.0, 0.01);
  // Setpoints stop: 0.5 s later the autopilot holds where it then was.
  const double last = sim.time();
  run(last + 0.45, false);
  EXPECT_EQ(sim.autopilot().mode(), "OFFBOARD");
  double x_hold = 0.0;
  while (sim.autopilot().mode() == "OFFBOARD") {
    x_hold = sim.estimator().position().x();  // the autopilot updates before moving
    sim.step();
  }
  EXPECT_EQ(sim.autopilot().mode(), "AUTO.LOITER");
  EXPECT_NEAR(sim.time() - last, 0.5, 0.011);
  run(last + 6.0, false);
  EXPECT_NEAR(sim.vehicle().velocity.norm(), 0.0, 0.02);
  // It brakes from 1 m/s and comes back to the hold point (P control, gain 1 /s).
  EXPECT_NEAR(sim.estimator().position().x(), x_hold, 0.01);
}

// Height-triggered and one-shot faults: a pilot takeover at 1.5 m above the pad, an
// estimator reset, a refused disarm, a gust and a pad maneuver, each seen where it acts.
TEST(Simulation, CampaignFaultsActWhereTheyAreTriggered) {
  Scenario s = quietScenario();
  s.autopilot.drift_std = 0.0;
  s.autopilot.velocity_noise_std = 0.0;
  s.platform.motion = PlatformMotionKind::kLine;
  s.platform.speed = 0.5;
  auto fault = [](FaultKind k, double at_s, double at_height, double duration) {
    Fault f;
    f.kind = k;
    f.at_s = at_s;
    f.at_height = at_height;
    f.duration_s = duration;
    return f;
  };
  Fault takeover = fault(FaultKind::kPilotTakeover, 0.0, 1.5, 1.0);
  takeover.mode = "POSCTL";
  Fault jump = fault(FaultKind::kPositionJump, 1.0, -1.0, 1.0);
  jump.offset = Eigen::Vector3d(1.0, 0.0, 0.0);
  Fault gust = fault(FaultKind::kWindGust, 1.0, -1.0, 0.5);
  gust.velocity = Eigen::Vector2d(3.0, 0.0);
  Fault maneuver = fault(FaultKind::kPadManeuver, 0.5, -1.0, 2.0);
  maneuver.accel = 0.4;
  maneuver.yaw_rate_deg = 10.0;
  s.faults = {takeover,
              jump,
              gust,
              maneuver,
              fault(FaultKind::kArmingReject, 0.0, -1.0, 100.0),
              fault(FaultKind::kOperatorAbort, 0.0, 1.8, 1.0)};
  Simulation sim(s, 200.0);
  std::string why;
  const Eigen::Vector3d down(0.0, 0.0, -0.5);
  auto run = [&](double until) {
    while (sim.time() < until - 1e-9) {
      sim.onSetpoint(down, 0.0);
      sim.step();
    }
  };
  run(1.2);
  ASSERT_TRUE(sim.requestMode("OFFBOARD", &why));
  ASSERT_EQ(sim.autopilot().mode(), "OFFBOARD") << why;
  EXPECT_TRUE(sim.takeOperatorCommands().empty()) << "at 2 m, not yet 1.8 m";
  // The reset moved the local estimate by 1 m at t = 1 s; the vehicle did not move.
  EXPECT_NEAR(sim.estimator().position().x() - (sim.vehicle().position.x() - 1.0), 1.0, 1e-9);
  EXPECT_GT(sim.wind().x(), 2.5) << "the gust blows";
  run(3.0);
  EXPECT_LT(sim.wind().x(), 0.5) << "the gust is over";
  // Maneuver from 0.5 s to 2.5 s: 0.8 m/s more along a heading turned by 20 deg.
  const double heading = 20.0 * M_PI / 180.0;
  EXPECT_NEAR(sim.pad().velocity.x(), 1.3 * std::cos(heading), 0.02);
  EXPECT_NEAR(sim.pad().velocity.y(), 1.3 * std::sin(heading), 0.02);
  EXPECT_NEAR(sim.pad().yaw, heading, 1e-6);
  // The descent passed 1.8 m (operator abort) and 1.5 m (the pilot takes over).
  run(3.4);
  const std::vector<FaultKind> calls = sim.takeOperatorCommands();
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_EQ(calls[0], FaultKind::kOperatorAbort);
  EXPECT_EQ(sim.autopilot().mode(), "POSCTL");
  EXPECT_EQ(sim.autopilot().offboardRequestsAfterTakeover(), 0);
  sim.requestMode("OFFBOARD", &why);  // the stack fights the pilot: counted
  EXPECT_EQ(sim.autopilot().offboardRequestsAfterTakeover(), 1);
  EXPECT_FALSE(sim.requestArming(false, &why));
  EXPECT_NE(why.find("arming_reject"), std::string::npos);
  EXPECT_TRUE(sim.autopilot().armed());
  EXPECT_TRUE(std::isnan(sim.judge().outcome().disarm_height));
}

// Disarming in the air is recorded with the height it falls from.
TEST(Simulation, DisarmInTheAirRecordsTheHeight) {
  Simulation sim(quietScenario(), 200.0);
  std::string why;
  sim.step();
  ASSERT_TRUE(sim.requestArming(false, &why));
  while (!sim.finished()) sim.step();
  EXPECT_NEAR(sim.outcome().disarm_height, 2.0 - 0.1, 0.01);  // start 2 m, gear 0.1 m
  EXPECT_FALSE(sim.outcome().success);
}

TEST(CameraSensor, LatencyBlackoutFrozenFrames) {
  Scenario s = quietScenario();
  s.camera.width = 160;
  s.camera.height = 120;
  Fault blackout;
  blackout.kind = FaultKind::kCameraBlackout;
  blackout.at_s = 1.0;
  blackout.duration_s = 0.5;
  Fault frozen;
  frozen.kind = FaultKind::kFrozenFrames;
  frozen.at_s = 2.0;
  frozen.duration_s = 0.5;
  Fault spike;
  spike.kind = FaultKind::kLatencySpike;
  spike.at_s = 3.0;
  spike.duration_s = 0.2;
  spike.extra_latency_s = 0.3;
  s.faults = {blackout, frozen, spike};
  Simulation sim(s, 200.0);
  CameraSensor camera(s, sim.faults());
  std::vector<CameraFrame> frames;
  while (sim.time() < 4.0) {
    sim.step();
    if (auto c = sim.takeCameraCapture()) camera.capture(*c);
    for (auto& f : camera.popDue(sim.time())) {
      EXPECT_NEAR(sim.time(), f.delivery_time, 1e-9);
      frames.push_back(std::move(f));
    }
  }
  int in_blackout = 0, frozen_count = 0;
  const vpImage<unsigned char>* before_freeze = nullptr;
  for (const CameraFrame& f : frames) {
    const double lat = f.delivery_time - f.capture_time;
    if (f.capture_time >= 3.0 && f.capture_time < 3.2) {
      EXPECT_NEAR(lat, 0.67, 1e-9);
    } else if (f.capture_time < 2.9) {
      EXPECT_NEAR(lat, 0.37, 1e-9);
    }
    in_blackout += blackout.activeAt(f.capture_time);
    if (f.capture_time < 2.0) before_freeze = &f.image;
    if (frozen.activeAt(f.capture_time)) {
      ++frozen_count;
      EXPECT_TRUE(f.frozen);
      ASSERT_NE(before_freeze, nullptr);
      EXPECT_TRUE(
          std::equal(f.image.bitmap, f.image.bitmap + f.image.getSize(), before_freeze->bitmap));
    }
  }
  EXPECT_EQ(in_blackout, 0);
  EXPECT_EQ(frozen_count, 4);
  // 8 Hz over (0, 3.63]: 29 captures minus the 4 in the blackout.
  EXPECT_EQ(frames.size(), 25u);
}

}  // namespace
}  // namespace landing_sim
