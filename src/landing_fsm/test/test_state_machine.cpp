// Every transition and guard of LandingStateMachine, table-driven where the rows
// share a shape, plus the handshake, HOLD, frames, feed-forward and the limits.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "landing_fsm/state_machine.h"

namespace landing_fsm {
namespace {

constexpr double kDt = 1.0 / 30.0;

Params testParams() {
  Params p;
  p.stream_before_request_s = 0.5;
  p.track_dwell_s = 0.3;
  p.max_retries = 2;
  return p;
}

// A consistent world: autopilot in OFFBOARD and armed, fresh pose / velocity / UWB,
// pad seen at `relative` (pad_estimator's level frame: ENU axes) with the vehicle at
// `height` above it.
struct World {
  Inputs in;
  Eigen::Vector2d relative = Eigen::Vector2d::Zero();
  double height = 2.0;
  bool target_visible = true;
  // Tag unseen (!target_visible): pad_estimator still predicts the pad, published valid but
  // not visible, where the world says it is (false: no estimate at all).
  bool estimating = true;
  // false: no new detection, pad_estimator only predicts (LandingTarget.visible for its
  // visibility timeout, the detection's age growing from last_capture).
  bool detections = true;
  double last_capture = 0.0;
  // UWB: both tags' fixes reach the estimator (either dead: no relative fix).
  bool uwb_alive = true, pad_alive = true, pose_alive = true, velocity_alive = true;
  double last_uwb = -std::numeric_limits<double>::infinity();  // s, the estimator's last fix
  bool ever_seen = false;
  // m, pad_estimator's LandingTarget.surface_drop (NaN: no recent range)
  double surface_drop = std::numeric_limits<double>::quiet_NaN();
  // m, pad_estimator's LandingTarget.clearance (NaN: no recent range)
  double clearance = std::numeric_limits<double>::quiet_NaN();
  bool imu_alive = false;  // mavros/imu/data: off unless a test feeds the acceleration
  bool autopilot_alive = true;
  // m/s, ENU: the pad's velocity relative to the vehicle. The target's pad velocity is it
  // plus the vehicle's, as pad_estimator sums them (false: the test sets it itself).
  Eigen::Vector2d relative_velocity = Eigen::Vector2d::Zero();
  bool consistent_pad_velocity = true;

  World() {
    in.autopilot.connected = true;
    in.autopilot.armed = true;
    in.autopilot.mode = "OFFBOARD";
    in.pose.yaw = 0.0;
  }
  // Refreshes the stamps of every live input to `in.now`.
  void refresh() {
    const double t = in.now;
    auto stamp = [t](bool alive, bool* received, double* s) {
      if (alive) {
        *received = true;
        *s = t;
      }
    };
    stamp(autopilot_alive, &in.autopilot.received, &in.autopilot.stamp);
    stamp(pose_alive, &in.pose.received, &in.pose.stamp);
    stamp(velocity_alive, &in.velocity.received, &in.velocity.stamp);
    stamp(imu_alive, &in.acceleration.received, &in.acceleration.stamp);
    in.pose.position = Eigen::Vector3d(-relative.x(), -relative.y(), height);
    if (uwb_alive && pad_alive) last_uwb = t;
    in.target.uwb_age = t - last_uwb;
    in.target.surface_drop = surface_drop;
    in.target.clearance = clearance;
    ever_seen |= target_visible;
    // pad_estimator publishes while it has an estimate: from UWB, or predicted on after
    // the tag was lost.
    const bool estimate = std::isfinite(last_uwb) || (estimating && ever_seen);
    if (target_visible) {
      if (detections) last_capture = t;
      in.target.received = true;
      in.target.stamp = t;
      in.target.valid = true;
      in.target.visible = true;
      in.target.height_valid = true;
      in.target.height = height;
      in.target.detection_age = t - last_capture;
      in.target.position = Eigen::Vector3d(relative.x(), relative.y(), -height);
      if (consistent_pad_velocity) {
        in.target.pad_velocity = relative_velocity + in.velocity.velocity.head<2>();
      }
    } else if (estimating && estimate) {
      in.target.received = true;
      in.target.valid = true;
      in.target.height_valid = true;
      in.target.stamp = t;
      in.target.visible = false;
      in.target.detection_age = t - last_capture;
      in.target.position = Eigen::Vector3d(relative.x(), relative.y(), -height);
      in.target.height = height;
      if (consistent_pad_velocity) {
        in.target.pad_velocity = relative_velocity + in.velocity.velocity.head<2>();
      }
    }
  }
};

class StateMachineTest : public ::testing::Test {
 public:
  StateMachineTest() : machine(testParams()) {}

  Output step(int ticks = 1) {
    Output out;
    for (int k = 0; k < ticks; ++k) {
      world.in.now += kDt;
      world.refresh();
      out = machine.update(world.in);
      check(out);
    }
    return out;
  }
  // Steps until `state` or `max_ticks`; returns the last output.
  Output stepUntil(State state, int max_ticks = 300) {
    Output out;
    for (int k = 0; k < max_ticks; ++k) {
      out = step();
      if (out.state == state) break;
    }
    return out;
  }
  void check(const Output& out) {
    const Params& p = machine.params();
    ASSERT_TRUE(out.velocity_enu.allFinite());
    ASSERT_LE(out.velocity_enu.head<2>().norm(), p.max_horizontal_speed + 1e-9);
    ASSERT_LE(out.velocity_enu.z(), p.max_up_speed + 1e-9);
    ASSERT_GE(out.velocity_enu.z(), -p.max_down_speed - 1e-9);
    if (has_last) {
      ASSERT_LE((out.velocity_enu - last_command).norm(), p.max_accel * kDt + 1e-9);
    }
    last_command = out.velocity_enu;
    has_last = true;
  }
  void start() {
    std::string why;
    ASSERT_TRUE(machine.start(world.in.now, &why)) << why;
  }

  // Drivers into each starting state of the transition table.
  void toUwbGuidance() {
    world.target_visible = false;
    world.height = 3.0;
    step();
    start();
    ASSERT_EQ(step().state, State::kUwbGuidance);
  }
  void toTracking() {
    toUwbGuidance();
    world.target_visible = true;
    world.height = 2.0;
    world.relative = Eigen::Vector2d(0.5, 0.0);
    ASSERT_EQ(step().state, State::kTracking);
  }
  void toDescending() {
    toTracking();
    world.relative = Eigen::Vector2d(0.02, 0.0);
    ASSERT_EQ(stepUntil(State::kDescending, 30).state, State::kDescending);
  }
  void toTouchdown() {
    toDescending();
    world.height = 0.3;
    ASSERT_EQ(step().state, State::kTouchdown);
  }

  World world;
  LandingStateMachine machine;
  Eigen::Vector3d last_command = Eigen::Vector3d::Zero();
  bool has_last = false;
};

struct TransitionRow {
  const char* name;
  std::function<void(StateMachineTest*)> setup;  // reach the starting state
  std::function<void(World*)> event;             // then change the world
  int ticks;                                     // step this many ticks
  State expected;
  const char* reason;  // substring of the reason
  unsigned retries;
};

class TransitionTable : public StateMachineTest,
                        public ::testing::WithParamInterface<TransitionRow> {};

TEST_P(TransitionTable, GoesWhereItShould) {
  const TransitionRow& row = GetParam();
  row.setup(this);
  row.event(&world);
  const Output out = step(row.ticks);
  EXPECT_EQ(stateName(out.state), std::string(stateName(row.expected))) << out.reason;
  EXPECT_NE(out.reason.find(row.reason), std::string::npos) << out.reason;
  EXPECT_EQ(out.retries, row.retries);
}

auto uwb = [](StateMachineTest* t) { t->toUwbGuidance(); };
auto tracking = [](StateMachineTest* t) { t->toTracking(); };
auto descending = [](StateMachineTest* t) { t->toDescending(); };
auto touchdown = [](StateMachineTest* t) { t->toTouchdown(); };
// tag_servo keeps publishing, with visible = false, once the tag is gone.
auto lose_tag = [](World* w) {
  w->target_visible = false;
  w->in.target.visible = false;
};

const TransitionRow kRows[] = {
    {"tag_acquired", uwb, [](World* w) { w->target_visible = true; }, 1, State::kTracking,
     "tag_acquired", 0},
    // Stale for 1.33 s (timeout 1 s, grace 2 s): hovering; for 3.33 s: HOLD.
    {"uwb_gap_hovers", uwb, [](World* w) { w->uwb_alive = false; }, 40, State::kUwbGuidance,
     "uwb_stale, hovering", 0},
    {"pad_uwb_gap_hovers", uwb, [](World* w) { w->pad_alive = false; }, 40, State::kUwbGuidance,
     "uwb_stale, hovering", 0},
    {"uwb_stale", uwb, [](World* w) { w->uwb_alive = false; }, 100, State::kHold, "uwb_stale", 0},
    {"pad_uwb_stale", uwb, [](World* w) { w->pad_alive = false; }, 100, State::kHold, "uwb_stale",
     0},
    {"aligned_after_dwell", tracking,
     [](World* w) {
       w->relative = {0.1, 0.05};
     },
     12, State::kDescending, "aligned", 0},
    {"dwell_not_yet", tracking,
     [](World* w) {
       w->relative = {0.1, 0.05};
     },
     5, State::kTracking, "tag_acquired", 0},
    {"outside_tolerance", tracking,
     [](World* w) {
       w->relative = {0.2, 0.0};
     },
     30, State::kTracking, "tag_acquired", 0},
    {"height_off", tracking,
     [](World* w) {
       w->relative = {0.0, 0.0};
       w->height = 2.5;
     },
     30, State::kTracking, "tag_acquired", 0},
    {"tracking_tag_lost", tracking, lose_tag, 25, State::kUwbGuidance, "tag_lost", 1},
    {"error_grew", descending,
     [](World* w) {
       w->relative = {0.3, 0.0};
     },
     11, State::kTracking, "error_grew", 0},
    {"error_jump_ignored", descending,
     [](World* w) {
       w->relative = {0.3, 0.0};
     },
     8, State::kDescending, "aligned", 0},
    {"tag_lost_high", descending, lose_tag, 25, State::kUwbGuidance, "tag_lost_high", 1},
    {"tag_lost_low", descending,
     [](World* w) {
       w->height = 0.35;
       w->relative = {0.1, 0.0};  // outside tol(0.35) but inside the exit threshold
       lose_tag(w);
     },
     1, State::kTouchdown, "tag_lost_low", 0},
    {"below_touch_height", descending, [](World* w) { w->height = 0.35; }, 1, State::kTouchdown,
     "below_touch_height", 0},
    {"below_touch_height_off_centre", descending,
     [](World* w) {
       w->height = 0.35;
       w->relative = {0.09, 0.0};  // outside tol(0.35): TOUCHDOWN decides disarm or retry
     },
     1, State::kTouchdown, "below_touch_height", 0},
    {"touchdown_unsafe_error", touchdown,
     [](World* w) {
       w->height = 0.05;
       w->relative = {0.16, 0.0};
     },
     1, State::kUwbGuidance, "touchdown_unsafe", 1},
    {"touchdown_unsafe_rel_speed", touchdown,
     [](World* w) {
       w->height = 0.05;
       w->relative_velocity = {0.5, 0.0};
     },
     1, State::kUwbGuidance, "touchdown_unsafe", 1},
    {"touchdown_error", touchdown,
     [](World* w) {
       w->relative = {0.25, 0.0};
     },
     1, State::kUwbGuidance, "touchdown_error", 1},
    {"touchdown_timeout", touchdown,
     [](World* w) {
       w->in.velocity.velocity.z() = -0.3;  // still descending, never low enough
       lose_tag(w);
     },
     // 4 s + 3 x 0.3 s (the unidentified lead) of pauses for alignment: 4.9 s
     150, State::kUwbGuidance, "touchdown_timeout", 1},
    {"offboard_lost", descending, [](World* w) { w->in.autopilot.mode = "POSCTL"; }, 1,
     State::kHold, "offboard_lost", 0},
    {"autopilot_lost", tracking, [](World* w) { w->autopilot_alive = false; }, 100, State::kHold,
     "autopilot_lost", 0},
    {"autopilot_disconnected", uwb, [](World* w) { w->in.autopilot.connected = false; }, 1,
     State::kHold, "autopilot_lost", 0},
    // Telemetry stale for 0.67 s (timeout 0.5 s, grace 2 s): hovering; for 3 s: HOLD.
    {"pose_gap_hovers", tracking, [](World* w) { w->pose_alive = false; }, 20, State::kTracking,
     "pose_stale, hovering", 0},
    {"velocity_gap_hovers", descending, [](World* w) { w->velocity_alive = false; }, 20,
     State::kDescending, "velocity_stale, hovering", 0},
    {"pose_stale", tracking, [](World* w) { w->pose_alive = false; }, 90, State::kHold,
     "pose_stale", 0},
    {"velocity_stale", descending, [](World* w) { w->velocity_alive = false; }, 90, State::kHold,
     "velocity_stale", 0},
    {"disarmed_externally", tracking, [](World* w) { w->in.autopilot.armed = false; }, 1,
     State::kHold, "disarmed_externally", 0},
    {"disarmed_by_autopilot", touchdown, [](World* w) { w->in.autopilot.armed = false; }, 1,
     State::kDone, "disarmed_by_autopilot", 0},
};

INSTANTIATE_TEST_SUITE_P(All, TransitionTable, ::testing::ValuesIn(kRows),
                         [](const auto& info) { return std::string(info.param.name); });

TEST_F(StateMachineTest, StartsOnlyWhenNotActiveAndAbortsToHold) {
  std::string why;
  EXPECT_FALSE(machine.abort(0.0, &why));
  toTracking();
  EXPECT_FALSE(machine.start(world.in.now, &why));
  EXPECT_TRUE(machine.abort(world.in.now, &why));
  Output out = step();
  EXPECT_EQ(out.state, State::kHold);
  EXPECT_EQ(out.reason, "abort");
  // An operator start leaves HOLD with fresh retries.
  start();
  out = step();
  EXPECT_EQ(out.state, State::kTracking);
  EXPECT_EQ(out.retries, 0u);
}

// A landed, disarmed vehicle must not be re-launched by a stray start.
TEST_F(StateMachineTest, StartIsRefusedAfterDone) {
  toTouchdown();
  world.height = 0.05;
  world.relative = {0.02, 0.01};
  ASSERT_TRUE(step().request_disarm);
  world.in.autopilot.armed = false;
  ASSERT_EQ(step().state, State::kDone);
  std::string why;
  EXPECT_FALSE(machine.start(world.in.now, &why));
  EXPECT_NE(why.find("DONE"), std::string::npos) << why;
  EXPECT_FALSE(machine.abort(world.in.now, &why));
  // Still DONE, zero setpoints, and never an OFFBOARD or arming request (arm_on_start).
  Params p = testParams();
  p.arm_on_start = true;
  machine.setParams(p);
  world.in.autopilot.mode = "POSCTL";
  for (int k = 0; k < 90; ++k) {
    const Output out = step();
    ASSERT_EQ(out.state, State::kDone);
    // The last touchdown command ramps to zero at the slew limit (< 1 s).
    if (k >= 30) {
      ASSERT_TRUE(out.velocity_enu.isZero()) << k;
    }
    ASSERT_FALSE(out.request_offboard || out.request_arm || out.request_disarm);
  }
  EXPECT_FALSE(machine.start(world.in.now, &why));
  EXPECT_EQ(machine.state(), State::kDone);
}

// A second start while landing is refused and changes nothing: the retries spent
// and the confirmed handshake stay as they were.
TEST_F(StateMachineTest, StartWhileLandingIsRefusedAndChangesNothing) {
  toTracking();
  world.target_visible = false;
  ASSERT_EQ(stepUntil(State::kUwbGuidance).retries, 1u);
  std::string why;
  EXPECT_FALSE(machine.start(world.in.now, &why));
  EXPECT_EQ(why, "already landing (UWB_GUIDANCE)");
  world.target_visible = true;
  ASSERT_EQ(step().state, State::kTracking);
  for (int k = 0; k < 10; ++k) {
    EXPECT_FALSE(machine.start(world.in.now, &why));
    const Output out = step();
    EXPECT_EQ(out.state, State::kTracking);
    EXPECT_EQ(out.reason, "tag_acquired");  // no transition (a start would say "start")
    EXPECT_EQ(out.retries, 1u);
    EXPECT_FALSE(out.request_offboard || out.request_arm);
  }
}

// Spends the retries of testParams() (2) by losing the tag in TRACKING three times.
Output spendRetries(StateMachineTest* t) {
  t->toTracking();
  for (unsigned attempt = 1; attempt <= 2; ++attempt) {
    t->world.target_visible = false;
    Output out = t->stepUntil(State::kUwbGuidance);
    EXPECT_EQ(out.state, State::kUwbGuidance);
    EXPECT_EQ(out.retries, attempt);
    t->world.target_visible = true;
    EXPECT_EQ(t->step().state, State::kTracking);
  }
  t->world.target_visible = false;
  return t->stepUntil(State::kFollow);
}

TEST_F(StateMachineTest, RetriesSpentFollowsThePadOnUwbByDefault) {
  Output out = spendRetries(this);
  ASSERT_EQ(out.state, State::kFollow);
  EXPECT_NE(out.reason.find("retries_spent after tag_lost: following the pad"), std::string::npos)
      << out.reason;
  // The pad drives away east at 1 m/s: the vehicle follows it, and never re-acquires
  // (a visible tag in FOLLOW does not start another attempt on its own).
  world.target_visible = true;
  for (int k = 0; k < 90; ++k) {
    world.relative = {4.0, 0.0};
    world.consistent_pad_velocity = false;
    world.in.target.pad_velocity = {1.0, 0.0};  // the estimator's
    out = step();
    ASSERT_EQ(out.state, State::kFollow);
  }
  EXPECT_GT(out.velocity_enu.x(), machine.params().uwb_max_speed);  // speed + pad velocity
  EXPECT_NEAR(out.velocity_enu.y(), 0.0, 1e-6);
  // The operator may try again from FOLLOW; an abort holds.
  std::string why;
  EXPECT_TRUE(machine.start(world.in.now, &why)) << why;
  EXPECT_EQ(step().state, State::kTracking);
  EXPECT_EQ(step().retries, 0u);
}

TEST_F(StateMachineTest, FollowEndsInHoldAfterItsTimeoutOrAnAbort) {
  Params p = testParams();
  p.follow_timeout_s = 2.0;
  machine.setParams(p);
  ASSERT_EQ(spendRetries(this).state, State::kFollow);
  Output out = stepUntil(State::kHold, 90);
  EXPECT_EQ(out.state, State::kHold);
  EXPECT_EQ(out.reason, "follow_timeout");

  p.follow_timeout_s = 300.0;
  machine = LandingStateMachine(p);
  has_last = false;
  ASSERT_EQ(spendRetries(this).state, State::kFollow);
  std::string why;
  EXPECT_TRUE(machine.abort(world.in.now, &why));
  EXPECT_EQ(step().state, State::kHold);
}

TEST_F(StateMachineTest, RetriesSpentHoldsWhenConfigured) {
  Params p = testParams();
  p.retries_spent_action = RetriesSpentAction::kHold;
  machine.setParams(p);
  const Output out = spendRetries(this);
  EXPECT_EQ(out.state, State::kHold);
  EXPECT_EQ(out.reason, "retries_spent after tag_lost");
  EXPECT_FALSE(out.request_land);
}

TEST_F(StateMachineTest, RetriesSpentLandsInPlaceThroughTheAutopilotButNeverOverAPilot) {
  Params p = testParams();
  p.retries_spent_action = RetriesSpentAction::kLand;
  machine.setParams(p);
  Output out = spendRetries(this);
  ASSERT_EQ(out.state, State::kHold);
  EXPECT_NE(out.reason.find("landing in place (AUTO.LAND)"), std::string::npos) << out.reason;
  // Requested at once, then every request_retry_s while still in OFFBOARD.
  int requests = out.request_land ? 1 : 0;
  for (int k = 0; k < 60; ++k) requests += step().request_land ? 1 : 0;  // 2 s
  EXPECT_EQ(requests, 2);
  // The pilot took over (POSCTL): never asked again.
  world.in.autopilot.mode = "POSCTL";
  for (int k = 0; k < 90; ++k) EXPECT_FALSE(step().request_land);
}

// The board's visibility (tag_servo/board_visibility) sets the heights.
BoardInput board(double fit, double detect, double footprint_half_per_m) {
  BoardInput b;
  b.received = true;
  b.fit_height = fit;
  b.detect_height = detect;
  b.footprint_half_per_m = footprint_half_per_m;
  return b;
}

TEST_F(StateMachineTest, HeightsAreDerivedFromTheBoardsVisibility) {
  const Params& p = machine.params();  // cruise 3 m, hover 2 m, touch 0.4 m, tolerance 0.15 m
  // No board message: the configured heights.
  Output out = step();
  EXPECT_EQ(out.derived.search_height, p.cruise_height);
  EXPECT_EQ(out.derived.hover_height, p.hover_height);
  EXPECT_EQ(out.derived.blind_height, p.touch_height);
  // A small tag, decodable only below 2.5 m: search at 80 % of it, hover below that.
  world.in.board = board(0.3, 2.5, 0.75);
  out = step();
  EXPECT_NEAR(out.derived.search_height, 2.0, 1e-9);
  EXPECT_NEAR(out.derived.hover_height, 2.0, 1e-9);  // the preferred 2 m fits under it
  EXPECT_NEAR(out.derived.blind_height, 0.3 + 0.15 / 0.75, 1e-9);
  // A large tag on a narrow camera (fits only above 1.5 m): hover high enough that the
  // tag with the tolerance's offset stays in view, blind below 1.5 m + offset.
  world.in.board = board(1.5, 30.0, 0.5);
  out = step();
  EXPECT_NEAR(out.derived.search_height, 3.0, 1e-9);
  EXPECT_NEAR(out.derived.hover_height, 1.3 * 1.5 + 0.15 / 0.5, 1e-9);
  EXPECT_NEAR(out.derived.blind_height, 1.5 + 0.15 / 0.5, 1e-9);
  // Unusable values are ignored by the ROS layer; NaN here is too.
  world.in.board = board(std::nan(""), 30.0, 0.5);
  out = step();
  EXPECT_EQ(out.derived.blind_height, p.touch_height);
}

TEST_F(StateMachineTest, TagLostBelowTheFitHeightIsExpectedAndDescendsOnThePrediction) {
  world.in.board = board(1.0, 30.0, 0.75);
  toDescending();
  world.height = 1.1;  // below the blind height 1.0 + 0.15 / 0.75 = 1.2 m
  step();
  lose_tag(&world);
  Output out = stepUntil(State::kTouchdown, 60);
  EXPECT_EQ(out.state, State::kTouchdown);
  EXPECT_EQ(out.reason, "tag_lost_below_fit_height");
  EXPECT_EQ(out.retries, 0u);
  EXPECT_LT(out.velocity_enu.z(), 0.0);
  // The touchdown from 1.1 m takes (1.1 - 0.4) / rate longer than the configured timeout
  // (the vehicle is still descending: not landed).
  world.in.velocity.velocity.z() = -0.3;
  const Params& p = machine.params();
  const int ticks = static_cast<int>((p.touchdown_timeout_s + 0.6 / p.touchdown_rate) / kDt);
  EXPECT_EQ(step(ticks).state, State::kTouchdown);
}

TEST_F(StateMachineTest, TagLostAboveTheFitHeightRetries) {
  world.in.board = board(1.0, 30.0, 0.75);
  toDescending();
  world.height = 1.5;
  step();
  lose_tag(&world);
  const Output out = stepUntil(State::kUwbGuidance, 60);
  EXPECT_EQ(out.state, State::kUwbGuidance);
  EXPECT_EQ(out.reason, "tag_lost_high");
}

TEST_F(StateMachineTest, TrackingThatNeverAlignsEndsInARetry) {
  toTracking();
  // The estimate stays 0.3 m off (a lag the law cannot close): align_timeout.
  world.relative = {0.3, 0.0};
  const Params& p = machine.params();
  // Bound: dwell + 2 x 0.3 m / (2.5 m/s) + 20 x the prior lead 0.3 s = 6.5 s.
  const double bound = p.track_dwell_s + 2.0 * 0.3 / p.max_horizontal_speed +
                       p.align_settle_responses * p.accel_feedforward_s;
  Output out = step(static_cast<int>(bound / kDt) - 3);
  EXPECT_EQ(out.state, State::kTracking);
  out = stepUntil(State::kUwbGuidance, 10);
  EXPECT_EQ(out.state, State::kUwbGuidance);
  EXPECT_EQ(out.reason, "align_timeout");
  EXPECT_EQ(out.retries, 1u);
}

// Aligned, then the tighter descent tolerance lost, again and again (a lagging vehicle
// on a fast pad): the cycles share one budget and end in a retry.
TEST_F(StateMachineTest, TrackingDescendingChatterEndsInARetry) {
  toTracking();
  Output out;
  int cycles = 0;
  for (int k = 0; k < 3000 && out.retries == 0; ++k) {
    // Inside the track tolerance while tracking, outside the descent's exit threshold
    // (1.5 x 0.15 m at 2 m) once descending.
    world.relative = {machine.state() == State::kDescending ? 0.3 : 0.05, 0.0};
    out = step();
    if (out.transitioned && out.state == State::kTracking) ++cycles;
  }
  EXPECT_GE(cycles, 2);
  EXPECT_EQ(out.retries, 1u);
  EXPECT_EQ(out.reason, "align_timeout");
}

TEST_F(StateMachineTest, DescentThatDoesNotProgressEndsInARetry) {
  toDescending();
  // Between the tolerance and the exit threshold: the descent fades to a standstill.
  world.relative = {0.14, 0.0};
  const Params& p = machine.params();
  const double budget = 2.0 * p.hover_height / p.descent_rate_min + p.descent_exit_s;
  Output out = step(static_cast<int>((budget - 0.5) / kDt));
  EXPECT_EQ(out.state, State::kDescending);
  out = stepUntil(State::kUwbGuidance, 30);
  EXPECT_EQ(out.reason, "descent_timeout");
}

TEST_F(StateMachineTest, NoDetectionOverThePadRetries) {
  Params p = testParams();
  p.acquire_timeout_s = 2.0;
  machine.setParams(p);
  toUwbGuidance();
  world.relative = {0.3, 0.0};  // inside the 1 m search radius, tag never seen
  Output out = step(static_cast<int>(1.9 / kDt));
  EXPECT_EQ(out.state, State::kUwbGuidance);
  out = stepUntil(State::kHold, 10);  // the fallback re-enters UWB_GUIDANCE
  EXPECT_EQ(out.reason, "tag_not_found");
  EXPECT_EQ(out.retries, 1u);
}

TEST_F(StateMachineTest, AlignToleranceIsNeverTighterThanTheEstimate) {
  toTracking();
  world.in.target.position_std = 0.01;
  EXPECT_EQ(step().derived.align_tolerance, machine.params().track_tolerance);
  world.in.target.position_std = 0.06;
  EXPECT_NEAR(step().derived.align_tolerance, 0.18, 1e-9);
  world.in.target.position_std = 1.0;  // capped at the touchdown's retry threshold
  EXPECT_NEAR(step().derived.align_tolerance, machine.params().touchdown_max_error, 1e-9);
}

TEST_F(StateMachineTest, DisarmsOnlyWhenSafeAndFinishesWhenDisarmed) {
  toTouchdown();
  world.height = 0.05;
  world.relative = {0.02, 0.01};
  Output out = step();
  EXPECT_TRUE(out.request_disarm);
  EXPECT_EQ(out.state, State::kTouchdown);
  // Rate-limited re-requests while still armed.
  int requests = 0;
  for (int k = 0; k < 31; ++k) requests += step().request_disarm ? 1 : 0;
  EXPECT_EQ(requests, 1);
  world.in.autopilot.armed = false;
  out = step();
  EXPECT_EQ(out.state, State::kDone);
  EXPECT_EQ(out.reason, "disarmed");
  EXPECT_TRUE(step(5).velocity_enu.isZero());
}

TEST_F(StateMachineTest, DisarmTimeoutHolds) {
  toTouchdown();
  world.height = 0.05;
  world.relative = {0.0, 0.0};
  step();
  const Output out = stepUntil(State::kHold, 200);
  EXPECT_EQ(out.reason, "disarm_timeout");
}

TEST_F(StateMachineTest, LandedDetectionDisarmsWithoutAHeight) {
  toTouchdown();
  // Tag lost: the estimator's height says 0.3 m (above disarm_height), but the vehicle
  // stopped moving down: it sits on the pad.
  world.target_visible = false;
  world.in.velocity.velocity = Eigen::Vector3d::Zero();
  Output out;
  bool requested = false;
  for (int k = 0; k < 30 && !requested; ++k) requested = (out = step()).request_disarm;
  EXPECT_TRUE(requested);
  EXPECT_NE(out.reason.find("landed"), std::string::npos) << out.reason;
}

// The last 0.3 m take about a second, too little for a slow vehicle to remove an offset:
// TOUCHDOWN descends only while aligned (DESCENDING's tolerance at that height) and hovers
// while the law re-centres it. The hover is still, but in the air: never "landed".
TEST_F(StateMachineTest, TouchdownHoversWhileOffTheToleranceAndThatHoverIsNotLanded) {
  toTouchdown();  // 0.3 m, the vehicle's measured vertical speed 0 throughout
  const double rate = machine.params().touchdown_rate;
  EXPECT_NEAR(step(10).velocity_enu.z(), -rate, 1e-9);
  // tol(0.3 m) = 0.05 + 0.05 * 0.3 = 0.065 m, exit 1.5 x = 0.0975 m: 0.1 m off hovers ...
  world.relative = {0.1, 0.0};
  Output out;
  bool disarm = false;
  for (int k = 0; k < 18; ++k) {  // 0.6 s, landed_time_s twice over
    out = step();
    disarm = disarm || out.request_disarm;
  }
  EXPECT_EQ(out.state, State::kTouchdown);
  EXPECT_FALSE(disarm) << out.reason;
  EXPECT_NEAR(out.velocity_enu.z(), 0.0, 1e-9);
  EXPECT_GT(out.velocity_enu.x(), 0.05);  // ... while the law closes the offset
  // Half-way between the tolerance and the exit threshold, half the rate (5 ticks: less
  // than landed_time_s, after which this world's vehicle, which never moves, would be
  // standing on the pad).
  world.relative = {(0.065 + 0.0975) / 2.0, 0.0};
  EXPECT_NEAR(step(5).velocity_enu.z(), -rate / 2.0, 1e-3);
  // Off the tolerance but blind: the dead-reckoned error only grows with waiting, so the
  // descent goes on (the tag comes back at once here).
  world.relative = {0.1, 0.0};
  step();
  lose_tag(&world);
  EXPECT_NEAR(step(5).velocity_enu.z(), -rate, 1e-3);
  EXPECT_EQ(step().state, State::kTouchdown);
  world.target_visible = true;
  // Aligned again: the descent resumes, and a vehicle that then stops moving down while
  // pushed is standing on the pad (all within touchdown_timeout_s).
  world.relative = {0.01, 0.0};
  EXPECT_NEAR(step(5).velocity_enu.z(), -rate, 1e-3);
  for (int k = 0; k < 30 && !out.request_disarm; ++k) out = step();
  EXPECT_TRUE(out.request_disarm);
  EXPECT_NE(out.reason.find("landed"), std::string::npos) << out.reason;
}

// tag_servo predicts for a second after the last detection, and the target stays
// visible. An error then is predicted, not measured: waiting on it only lengthens the
// extrapolation, so neither TOUCHDOWN nor DESCENDING pauses for it (the detections' own
// rhythm, 30 Hz here, says when the next one was due).
TEST_F(StateMachineTest, TouchdownPausesOnAMeasuredErrorOnly) {
  toTouchdown();
  const double rate = machine.params().touchdown_rate;
  world.relative = {0.1, 0.0};  // outside the exit threshold (0.0975 m at 0.3 m)
  EXPECT_NEAR(step(3).velocity_enu.z(), 0.0, 1e-9);  // measured: it waits
  world.detections = false;
  // Three frames missed (2.5 intervals), then the slew limit's 3 ticks to the full rate.
  Output out = step(8);
  EXPECT_EQ(out.state, State::kTouchdown);
  EXPECT_NEAR(out.velocity_enu.z(), -rate, 1e-3);
  world.detections = true;
  EXPECT_NEAR(step(4).velocity_enu.z(), 0.0, 1e-9);  // seen again: it waits again
}

TEST_F(StateMachineTest, DescentFadesOnAMeasuredErrorOnly) {
  toDescending();
  world.height = 1.0;
  world.relative = {0.0, 0.0};
  const double full = step(30).velocity_enu.z();
  world.relative = {0.125, 0.0};  // tol(1.0) = 0.1, exit at 0.15: half the rate
  EXPECT_NEAR(step(30).velocity_enu.z(), full / 2, 1e-3);
  world.detections = false;
  EXPECT_NEAR(step(10).velocity_enu.z(), full, 1e-3);
}

// Below the board's fit height the descent ends on the prediction, whose error grows with
// its horizon: it is flown at least at touchdown_rate, above it at the schedule's rate.
TEST_F(StateMachineTest, BelowTheFitHeightTheDescentIsFlownAtLeastAtTheTouchdownRate) {
  Params p = testParams();
  p.descent_rate_per_m = 0.0;  // the schedule: 0.2 m/s at every height
  p.touchdown_rate = 0.5;
  machine.setParams(p);
  world.in.board = board(1.0, 30.0, 0.75);  // blind below 1.0 + 0.15 / 0.75 = 1.2 m
  toDescending();
  world.relative = {0.0, 0.0};
  world.height = 1.5;
  EXPECT_NEAR(step(30).velocity_enu.z(), -p.descent_rate_min, 1e-6);
  world.height = 1.1;
  const Output out = step(30);
  EXPECT_EQ(out.state, State::kDescending);
  EXPECT_NEAR(out.velocity_enu.z(), -p.touchdown_rate, 1e-6);
}

// A vehicle that cannot align (a pad curving faster than it follows) would wait until a
// retry; after 3 response times (lead 0.3 s unidentified: 0.9 s) the contact decides.
TEST_F(StateMachineTest, TouchdownWaitsForAlignmentThreeResponseTimesAtMost) {
  toTouchdown();
  const double rate = machine.params().touchdown_rate;
  world.relative = {0.1, 0.0};  // outside the exit threshold (0.0975 m at 0.3 m)
  EXPECT_NEAR(step(24).velocity_enu.z(), 0.0, 1e-9);    // 0.8 s: still waiting
  EXPECT_NEAR(step(10).velocity_enu.z(), -rate, 1e-3);  // 1.13 s: descending again
  EXPECT_EQ(step().state, State::kTouchdown);
}

// A slow vehicle (vertical velocity lag 1 s after 0.2 s of dead time, the lead known as
// 1.2 s) paused for alignment in TOUCHDOWN resumes at a rate faded by the error to just over
// 2 x landed_speed: it is still for longer than landed_time_s twice over, in the air. The
// contact test waits out its lag before a still vehicle counts as standing on the pad.
TEST_F(StateMachineTest, ASlowVehicleResumingFromAPauseIsNotLandedInTheAir) {
  Params p = testParams();
  p.accel_feedforward_s = 1.2;
  machine.setParams(p);
  const double tau = 1.0;
  std::deque<double> sent(6, 0.0);  // 0.2 s of dead time
  double vz = 0.0;
  // One tick of the vehicle: the setpoint sent 0.2 s ago, a first-order lag, the pad below
  // stopping it.
  auto fly = [&](const Output& out) {
    sent.push_back(out.velocity_enu.z());
    vz += (sent.front() - vz) * (1.0 - std::exp(-kDt / tau));
    sent.pop_front();
    world.height = std::max(world.height + vz * kDt, 0.0);
    if (world.height == 0.0) vz = 0.0;
    world.in.velocity.velocity.z() = vz;
  };
  toTouchdown();  // 0.3 m, at rest
  // tol(0.3 m) = 0.065 m, exit 0.0975 m: 0.0856 m off fades touchdown_rate 0.3 m/s to
  // 0.11 m/s (2 x landed_speed = 0.1 m/s).
  world.relative = {0.0856, 0.0};
  Output out;
  for (int k = 0; k < 300 && !out.request_disarm; ++k) fly(out = step());
  EXPECT_TRUE(out.request_disarm) << out.reason;
  EXPECT_LE(world.height, p.disarm_height) << out.reason;
}

// Blind, the machine flies pad_estimator's prediction as it is: the pad moving east at
// 0.3 m/s in the estimate moves the error; nothing is dead-reckoned on top of it.
TEST_F(StateMachineTest, TouchdownFliesTheEstimatorsBlindPrediction) {
  toTouchdown();
  world.relative = {0.0, 0.0};
  world.relative_velocity = {0.3, 0.0};
  step();
  lose_tag(&world);
  Output out;
  for (int k = 0; k < 15; ++k) {  // 0.5 s: the estimator carries the pad on
    world.relative.x() += 0.3 * kDt;
    out = step();
  }
  EXPECT_EQ(out.state, State::kTouchdown);
  EXPECT_NEAR(out.error_x, 0.3 * 15 * kDt, 1e-9);
  EXPECT_GT(out.velocity_enu.x(), 0.3);  // chasing with the fed-forward pad velocity
  // An estimate that stands still stays where it is, whatever velocity it carries.
  const double held = world.relative.x();
  out = step(10);
  EXPECT_NEAR(out.error_x, held, 1e-9);
}

// mavros' velocity is noisy; pad_estimator's relative velocity carries the noise of the
// sample it used, and its pad velocity is that velocity plus the same sample. The pad
// velocity fed forward is the estimator's, not its relative velocity plus the machine's
// own, different sample.
TEST_F(StateMachineTest, TheFedForwardPadVelocityIsTheEstimatorsNotAnotherSum) {
  toTouchdown();
  world.relative = {0.0, 0.0};
  world.consistent_pad_velocity = false;
  world.in.target.pad_velocity = {0.25, 0.0};
  world.relative_velocity = {0.15, 0.0};         // the estimator's sample: 0.1 m/s
  world.in.velocity.velocity = {0.3, 0.0, 0.0};  // the machine's: 0.3 m/s
  const Output out = step(10);
  EXPECT_EQ(out.state, State::kTouchdown);
  // 0.25 m/s at zero error, where the sum would feed 0.45 m/s forward.
  EXPECT_NEAR(out.velocity_enu.x(), 0.25, 0.02);
}

// Without an estimate (none published, or stale) TOUCHDOWN has nothing to land on.
TEST_F(StateMachineTest, TouchdownWithoutAnEstimateRetries) {
  toTouchdown();
  world.estimating = false;  // and no UWB: pad_estimator publishes nothing
  world.uwb_alive = false;
  lose_tag(&world);
  const Output out =
      stepUntil(State::kUwbGuidance, int(machine.params().target_timeout_s / kDt) + 2);
  EXPECT_EQ(out.state, State::kUwbGuidance);
  EXPECT_EQ(out.reason, "touchdown_no_estimate");
}

// A pad raised 0.4 m (a car roof): past its edge the rangefinder reads the ground, 0.4 m
// farther than the estimate's pad, which pad_estimator reports as LandingTarget.
// surface_drop. Whatever the (blind) estimate says, the vehicle is beside the pad: no
// descent may go on there.
TEST_F(StateMachineTest, ASurfaceDropOverThePadsEdgeEndsTheDescentInARetry) {
  toDescending();
  world.surface_drop = 0.0;
  world.height = 0.3;
  ASSERT_EQ(step().state, State::kTouchdown);
  for (int k = 0; k < 5; ++k) {  // descending over the pad, the range a little noisy
    world.height -= 0.01;
    world.surface_drop = k % 2 ? 0.01 : -0.01;
    ASSERT_EQ(step().state, State::kTouchdown) << k;
  }
  world.surface_drop = 0.4;  // the beam passed the edge
  const Output out = step();
  EXPECT_EQ(out.state, State::kUwbGuidance);
  EXPECT_EQ(out.reason, "left_the_pad");
  EXPECT_GT(step(15).velocity_enu.z(), 0.0);  // climbing back (slewed at max_accel)
}

TEST_F(StateMachineTest, ASurfaceDropBelowTheThresholdOrOffOrUnknownKeepsDescending) {
  toDescending();
  world.height = 1.0;
  world.surface_drop = 0.1;  // a step of a ground-level pad's rim: below pad_edge_drop
  EXPECT_EQ(step().state, State::kDescending);
  world.surface_drop = std::numeric_limits<double>::quiet_NaN();  // no recent range
  EXPECT_EQ(step().state, State::kDescending);
  Params p = machine.params();
  p.pad_edge_drop = 0.0;  // off
  machine.setParams(p);
  world.surface_drop = 0.4;
  EXPECT_EQ(step().state, State::kDescending);
}

TEST_F(StateMachineTest, HandshakeStreamsFirstThenRequestsRateLimited) {
  Params p = testParams();
  p.arm_on_start = true;
  machine.setParams(p);
  world.in.autopilot.mode = "POSCTL";
  world.in.autopilot.armed = false;
  world.target_visible = false;
  world.height = 3.0;
  world.relative = {3.0, 0.0};
  step();
  start();
  std::vector<double> offboard_requests, arm_requests;
  for (int k = 0; k < 60; ++k) {
    const Output out = step();
    EXPECT_EQ(out.state, State::kUwbGuidance);
    EXPECT_TRUE(out.velocity_enu.isZero());  // nothing flies before the handshake
    if (out.request_offboard) offboard_requests.push_back(world.in.now);
    if (out.request_arm) arm_requests.push_back(world.in.now);
  }
  ASSERT_EQ(offboard_requests.size(), 2u);
  EXPECT_GE(offboard_requests[0], p.stream_before_request_s);
  EXPECT_NEAR(offboard_requests[1] - offboard_requests[0], p.request_retry_s, kDt + 1e-9);
  EXPECT_EQ(arm_requests.size(), 2u);
  world.in.autopilot.mode = "OFFBOARD";
  world.in.autopilot.armed = true;
  const Output out = step();
  EXPECT_FALSE(out.request_offboard);
  EXPECT_GT(out.velocity_enu.head<2>().norm(), 0.0);  // guidance flies now
}

TEST_F(StateMachineTest, HandshakeTimesOutToHold) {
  world.in.autopilot.mode = "POSCTL";
  step();
  start();
  const Output out = stepUntil(State::kHold, 400);
  EXPECT_EQ(out.reason, "offboard_timeout");
}

TEST_F(StateMachineTest, NeverFightsAPilotModeChange) {
  toTracking();
  world.in.autopilot.mode = "POSCTL";
  for (int k = 0; k < 100; ++k) {
    const Output out = step();
    EXPECT_FALSE(out.request_offboard);
    EXPECT_FALSE(out.request_arm);
    EXPECT_EQ(out.state, State::kHold);
  }
}

TEST_F(StateMachineTest, NoRequestsWhenIdle) {
  world.in.autopilot.mode = "POSCTL";
  for (int k = 0; k < 100; ++k) {
    const Output out = step();
    EXPECT_FALSE(out.request_offboard || out.request_arm || out.request_disarm);
    EXPECT_EQ(out.state, State::kIdle);
    EXPECT_TRUE(out.velocity_enu.isZero());
  }
}

TEST_F(StateMachineTest, HoldStopsHorizontallyAndClimbsForAWhile) {
  Params p = testParams();
  p.hold_climb_rate = 0.5;
  p.hold_climb_s = 1.5;
  machine.setParams(p);
  toTracking();
  world.relative = {2.0, 0.0};
  step(20);
  std::string why;
  machine.abort(world.in.now, &why);
  Output out = step(28);  // the slew limit needs 0.8 s to stop 2.4 m/s
  EXPECT_NEAR(out.velocity_enu.head<2>().norm(), 0.0, 1e-9);
  EXPECT_NEAR(out.velocity_enu.z(), 0.5, 1e-9);
  out = step(30);
  EXPECT_NEAR(out.velocity_enu.norm(), 0.0, 1e-9);
}

TEST_F(StateMachineTest, UwbGuidanceFliesToThePadAtCruiseHeightAndSlowsDown) {
  toUwbGuidance();
  const Params& p = machine.params();
  // Far away, 1 m below cruise: full speed towards the pad, climbing.
  world.relative = {8.0, 6.0};
  world.height = p.cruise_height - 1.0;
  Output out = step(40);
  EXPECT_NEAR(out.velocity_enu.head<2>().norm(), p.uwb_max_speed, 1e-6);
  EXPECT_NEAR(out.velocity_enu.x() / out.velocity_enu.y(), 8.0 / 6.0, 1e-6);
  EXPECT_NEAR(out.velocity_enu.z(), p.uwb_kp_z * 1.0, 1e-6);
  // Half the slow-down radius away: half the speed.
  world.relative = {0.0, -p.uwb_slowdown_radius / 2};
  world.height = p.cruise_height;
  out = step(40);
  EXPECT_NEAR(out.velocity_enu.y(), -p.uwb_max_speed / 2, 1e-6);
  EXPECT_NEAR(out.velocity_enu.z(), 0.0, 1e-6);
}

// Before a tag pose the pad's height is UWB's: at cruise height by it, but 0.8 m over the
// ground by the rangefinder (random_094 of eval-random seed 1 touched the ground so), the
// vehicle climbs on the rangefinder; the ground beside a raised pad (farther than the pad)
// changes nothing.
TEST_F(StateMachineTest, UwbGuidanceKeepsClearOfTheSurfaceUnderTheRangefinder) {
  toUwbGuidance();
  const Params& p = machine.params();
  world.relative = {8.0, 6.0};
  world.height = p.cruise_height;
  world.clearance = 0.8;
  Output out = step(40);
  EXPECT_EQ(out.state, State::kUwbGuidance);
  EXPECT_NEAR(out.velocity_enu.z(), std::min(p.uwb_kp_z * (p.cruise_height - 0.8), p.max_up_speed),
              1e-6);
  world.clearance = p.cruise_height + 0.6;  // beside a pad 0.6 m high
  out = step(40);
  EXPECT_NEAR(out.velocity_enu.z(), 0.0, 1e-6);
  world.clearance = std::numeric_limits<double>::quiet_NaN();  // no range: the estimate's
  out = step(40);
  EXPECT_NEAR(out.velocity_enu.z(), 0.0, 1e-6);
}

TEST_F(StateMachineTest, UwbGapHoversInPlaceThenResumesOrHolds) {
  toUwbGuidance();
  const Params& p = machine.params();
  world.relative = {8.0, 6.0};
  Output out = step(40);
  ASSERT_NEAR(out.velocity_enu.head<2>().norm(), p.uwb_max_speed, 1e-6);
  // The localizer falls behind: past uwb_timeout_s the vehicle stops in place
  // (slew-limited), still in UWB_GUIDANCE, no request, no retry spent.
  world.uwb_alive = false;
  out = step(static_cast<int>((p.uwb_timeout_s + 1.0) / kDt));
  EXPECT_EQ(out.state, State::kUwbGuidance);
  EXPECT_EQ(out.reason, "uwb_stale, hovering");
  EXPECT_NEAR(out.velocity_enu.head<2>().norm(), 0.0, 1e-9);
  EXPECT_FALSE(out.request_offboard || out.request_arm || out.request_disarm);
  EXPECT_EQ(out.retries, 0u);
  // Fixes return: guidance resumes towards the pad.
  world.uwb_alive = true;
  out = step(40);
  EXPECT_EQ(out.state, State::kUwbGuidance);
  EXPECT_EQ(out.reason, "uwb_resumed");
  EXPECT_NEAR(out.velocity_enu.head<2>().norm(), p.uwb_max_speed, 1e-6);
  // A gap longer than the grace: HOLD, stopped.
  world.uwb_alive = false;
  out = stepUntil(State::kHold, 200);
  EXPECT_EQ(out.state, State::kHold);
  EXPECT_EQ(out.reason, "uwb_stale");
  EXPECT_NEAR(world.in.now - world.last_uwb, p.uwb_timeout_s + p.stale_grace_s, 2 * kDt);
  out = step(30);
  EXPECT_NEAR(out.velocity_enu.head<2>().norm(), 0.0, 1e-9);
}

TEST_F(StateMachineTest, FirstUwbFixIsAwaitedAsLongAsTheHandshake) {
  world.uwb_alive = false;
  world.target_visible = false;
  step();
  start();
  const Params& p = machine.params();
  Output out = step(static_cast<int>((p.handshake_timeout_s - 0.5) / kDt));
  EXPECT_EQ(out.state, State::kUwbGuidance);
  EXPECT_EQ(out.reason, "uwb_stale, hovering");
  EXPECT_NEAR(out.velocity_enu.head<2>().norm(), 0.0, 1e-9);
  out = step(static_cast<int>(1.0 / kDt));
  EXPECT_EQ(out.state, State::kHold);
  EXPECT_EQ(out.reason, "uwb_stale");
}

TEST_F(StateMachineTest, TelemetryGapStopsInPlaceThenResumes) {
  toTracking();
  world.relative = {0.5, 0.0};
  Output out = step(10);
  ASSERT_GT(out.velocity_enu.head<2>().norm(), 0.1);
  world.pose_alive = false;
  out = step(static_cast<int>(1.5 / kDt));
  EXPECT_EQ(out.state, State::kTracking);
  EXPECT_EQ(out.reason, "pose_stale, hovering");
  EXPECT_NEAR(out.velocity_enu.norm(), 0.0, 1e-9);
  world.pose_alive = true;
  out = step(5);
  EXPECT_EQ(out.state, State::kTracking);
  EXPECT_EQ(out.reason, "telemetry_resumed");
  EXPECT_GT(out.velocity_enu.head<2>().norm(), 0.1);
}

// The pad's velocity is the estimator's (from its UWB fixes and the vehicle's velocity):
// flown on top of the guidance at once, nothing fitted here.
TEST_F(StateMachineTest, UwbGuidanceFeedsTheEstimatorsPadVelocityForward) {
  toUwbGuidance();
  world.relative = {0.0, 0.0};
  world.consistent_pad_velocity = false;
  world.in.target.pad_velocity = {0.9, 0.0};
  const Output out = step(60);
  EXPECT_NEAR(out.velocity_enu.x(), 0.9, 0.01);
}

// The estimate is in the level frame (ENU axes), flown as it is: the heading enters only
// the status's base_stabilized error.
TEST_F(StateMachineTest, TrackingFliesTheLevelFrameEstimateWhateverTheHeading) {
  toTracking();
  world.in.pose.yaw = M_PI / 2;  // nose north: base_stabilized x = north
  world.relative = {0.0, 1.0};   // pad 1 m north: ahead
  const Output out = step(30);
  EXPECT_GT(out.velocity_enu.y(), 0.5);
  EXPECT_NEAR(out.velocity_enu.x(), 0.0, 0.05);
  EXPECT_NEAR(out.error_x, 1.0, 1e-9);  // status error stays in base_stabilized
}

TEST_F(StateMachineTest, TrackingFeedsThePadVelocityForward) {
  toTracking();
  world.relative = {0.0, 0.0};
  // Vehicle flies east at 0.5 m/s and sees the pad moving away at +0.3 m/s: the pad
  // moves at 0.8 m/s, which is what the command must contain at zero error.
  world.in.velocity.velocity = Eigen::Vector3d(0.5, 0.0, 0.0);
  world.relative_velocity = {0.3, 0.0};
  const Output out = step(30);
  EXPECT_NEAR(out.velocity_enu.x(), 0.8, 0.02);
}

// The machine fits nothing: a pad whose velocity turns (vy growing at 0.5 m/s^2) is led by
// an acceleration only when the estimator gives one.
TEST_F(StateMachineTest, TrackingLeadsACurvingPadOnlyByTheEstimatorsAcceleration) {
  toTracking();
  world.relative = {0.0, 0.0};
  Output out;
  for (int k = 0; k < 45; ++k) {
    world.relative_velocity = {1.0, 0.5 * k * kDt};
    out = step();
  }
  EXPECT_NEAR(out.velocity_enu.y(), 0.5 * 44 * kDt, 0.02);  // no lead: no acceleration given
  EXPECT_NEAR(out.velocity_enu.x(), 1.0, 0.02);
  world.in.target.acceleration_estimated = true;
  world.in.target.acceleration = {0.0, 0.5};
  for (int k = 45; k < 60; ++k) {
    world.relative_velocity = {1.0, 0.5 * k * kDt};
    out = step();
  }
  // Not identified yet (no vehicle response in this world): the configured lead.
  EXPECT_FALSE(out.derived.response_identified);
  EXPECT_EQ(out.derived.lead_s, machine.params().accel_feedforward_s);
  const double vy = 0.5 * 59 * kDt + 0.5 * machine.params().accel_feedforward_s;
  EXPECT_NEAR(out.velocity_enu.y(), vy, 0.02);
}

// Without the IMU the observer differentiates the velocity; with it (the acceleration of
// the last tick), it reads the acceleration: both find the gust.
class DisturbanceSourceTest : public StateMachineTest, public testing::WithParamInterface<bool> {};

TEST_P(DisturbanceSourceTest, TrackingTakesTheVehiclesVelocityDisturbanceOffTheCommand) {
  const bool imu = GetParam();
  world.imu_alive = imu;
  Params p = machine.params();
  p.track_tolerance = 0.01;          // never aligned: TRACKING throughout ...
  p.align_settle_responses = 200.0;  // ... within its budget
  // kp_xy and kd_xy as configured: the gains raised with the response (kp 2.5 here) swing
  // the vehicle harder, and what the 10 %-off model misses grows with its acceleration
  // (0.233 instead of 0.225 from the accelerometer); the observer is what is tested.
  p.tracking_damping = 0.0;
  machine.setParams(p);
  toTracking();
  // A vehicle answering as tau dv/dt + v = u + d (tau 0.5 s) over a pad swaying +-0.6 m
  // (the excitation that identifies the response); from 15 s a gust its autopilot does
  // not reject adds d = 0.2 m/s east.
  const double tau = 0.5;
  Eigen::Vector2d vehicle = Eigen::Vector2d(-0.5, 0.0), v = Eigen::Vector2d::Zero();
  Eigen::Vector2d acceleration = Eigen::Vector2d::Zero();
  Eigen::Vector2d disturbance_sum = Eigen::Vector2d::Zero();
  int disturbance_ticks = 0;
  Output out;
  for (int k = 0; k < 25 * 30; ++k) {
    const double t = k * kDt, w = 2.0 * M_PI / 4.0;
    const Eigen::Vector2d pad(0.6 * std::sin(w * t), 0.0),
        pad_velocity(0.6 * w * std::cos(w * t), 0.0);
    world.relative = pad - vehicle;
    world.relative_velocity = pad_velocity - v;
    world.in.velocity.velocity.head<2>() = v;
    world.in.acceleration.acceleration = acceleration;
    out = step();
    ASSERT_EQ(out.state, State::kTracking) << "at " << t << " s: " << out.reason;
    const Eigen::Vector2d d = t >= 15.0 ? Eigen::Vector2d(0.2, 0.0) : Eigen::Vector2d::Zero();
    const Eigen::Vector2d u = out.velocity_enu.head<2>() + d;
    const Eigen::Vector2d v_next = u + std::exp(-kDt / tau) * (v - u);
    vehicle += 0.5 * (v + v_next) * kDt;
    acceleration = (v_next - v) / kDt;
    v = v_next;
    if (t >= 21.0) {
      disturbance_sum += out.velocity_disturbance;
      ++disturbance_ticks;
    }
  }
  ASSERT_TRUE(out.derived.response_identified);
  EXPECT_NEAR(out.derived.vehicle_tau, tau, 0.06);
  EXPECT_EQ(out.disturbance_from_acceleration, imu);
  // Over the sway's last period: the identified model is 10 % off (tau 0.45 s), and what
  // it misses of the swaying vehicle's acceleration is in the estimate too (the
  // observer makes the vehicle answer as the model does), periodic and of zero mean.
  // Within 15 % of the gust (0.214 from the velocity, 0.225 from the acceleration when
  // written): what the model misses does not all cancel over the period.
  const Eigen::Vector2d mean = disturbance_sum / disturbance_ticks;
  EXPECT_NEAR(mean.x(), 0.2, 0.03);
  EXPECT_NEAR(mean.y(), 0.0, 0.02);
}

INSTANTIATE_TEST_SUITE_P(VelocityOrImu, DisturbanceSourceTest, testing::Bool());

// A vehicle of velocity lag `tau` tracks a pad swaying +-0.6 m (period 4 s, its
// acceleration fed forward as tag_servo's filter would), long enough for its response to
// be identified; at 16 s, passing the middle at 0.94 m/s, the pad stops dead.
struct StopResponse {
  double sway_error = 0.0;  // m, largest |error| over the last 4 s of the sway (identified)
  double peak = 0.0;        // m, largest |error| after the stop (the vehicle runs on)
  double overshoot = 0.0;   // m, largest error past the pad after that peak
  double kp = 0.0;          // the proportional gain in force at the end
  double kd = 0.0;          // the derivative gain in force at the end
};

// `fed_forward` is the share of the sway's acceleration the target reports (the filter's
// estimate of a sway trails it: what it misses the vehicle follows T a late).
StopResponse stopResponse(const Params& params, double tau, double fed_forward = 1.0) {
  StopResponse r;
  LandingStateMachine machine(params);
  World world;
  Eigen::Vector2d vehicle = Eigen::Vector2d::Zero(), v = Eigen::Vector2d::Zero();
  world.refresh();
  machine.update(world.in);
  std::string why;
  if (!machine.start(world.in.now, &why)) {
    ADD_FAILURE() << "start refused: " << why;
    return r;
  }
  double peak_sign = 0.0;
  for (int k = 0; k < 26 * 30; ++k) {
    const double t = k * kDt, w = 2.0 * M_PI / 4.0;
    const bool moving = t < 16.0;
    const Eigen::Vector2d pad(moving ? 0.6 * std::sin(w * t) : 0.0, 0.0),
        pad_velocity(moving ? 0.6 * w * std::cos(w * t) : 0.0, 0.0);
    world.relative = pad - vehicle;
    world.relative_velocity = pad_velocity - v;
    world.in.target.acceleration_estimated = true;
    world.in.target.acceleration = {moving ? -fed_forward * 0.6 * w * w * std::sin(w * t) : 0.0,
                                    0.0};
    world.in.velocity.velocity.head<2>() = v;
    world.in.now += kDt;
    world.refresh();
    const Output out = machine.update(world.in);
    // The world's height does not change: a descent, once aligned, tracks on at 2 m.
    if (out.state != State::kUwbGuidance && out.state != State::kTracking &&
        out.state != State::kDescending) {
      ADD_FAILURE() << "left tracking at " << t << " s: " << stateName(out.state) << " ("
                    << out.reason << ")";
      return r;
    }
    const double e = world.relative.x();
    if (t >= 12.0 && moving) r.sway_error = std::max(r.sway_error, std::abs(e));
    if (!moving) {
      if (std::abs(e) > r.peak) {
        r.peak = std::abs(e);
        peak_sign = e > 0.0 ? 1.0 : -1.0;
        r.overshoot = 0.0;
      }
      r.overshoot = std::max(r.overshoot, -peak_sign * e);
    }
    r.kp = out.derived.kp_xy;
    r.kd = out.derived.kd_xy;
    const Eigen::Vector2d u = out.velocity_enu.head<2>();
    const Eigen::Vector2d v_next = u + std::exp(-kDt / tau) * (v - u);
    vehicle += 0.5 * (v + v_next) * kDt;
    v = v_next;
  }
  return r;
}

// The law tracks throughout: TRACKING never times out on the error.
Params trackingOnly(Params p) {
  p.align_settle_responses = 200.0;
  return p;
}

// The stiffest kp the damping allows with kd at its bound: (1 + 0.8)^2 / (4 zeta^2 T).
double stiffestKp(const Params& p, double lag) {
  return std::pow(1.8, 2) / (4.0 * p.tracking_damping * p.tracking_damping * lag);
}

TEST_F(StateMachineTest, ASlowVehicleIsDampedByTheGainsItsResponseAllows) {
  Params p = trackingOnly(machine.params());
  const StopResponse damped = stopResponse(p, 1.0);
  // A lag of 1 s: kp 3.24 / (4 x 0.64 x 1) = 1.27 (above kp_xy 1.2), kd 0.8.
  EXPECT_NEAR(damped.kp, stiffestKp(p, 1.0), 0.1);
  EXPECT_NEAR(damped.kd, 0.8, 0.02);
  p.tracking_damping = 0.0;  // kp_xy and kd_xy as configured (1.2, 0.05): damping 0.48
  const StopResponse undamped = stopResponse(p, 1.0);
  EXPECT_EQ(undamped.kp, p.pid_xy.kp);
  EXPECT_EQ(undamped.kd, p.pid_xy.kd);
  // Damping 0.8 overshoots by 1.5 %, 0.48 by 18 % (second-order step response); the
  // same damping holds the sway closer.
  ASSERT_GT(damped.peak, 0.3);
  ASSERT_GT(undamped.peak, 0.3);
  EXPECT_LT(damped.overshoot, 0.05 * damped.peak);
  EXPECT_GT(undamped.overshoot, 0.1 * undamped.peak);
  EXPECT_LT(damped.sway_error, 0.5 * undamped.sway_error);
}

TEST_F(StateMachineTest, AFastVehicleIsTrackedStifferAtTheSameDamping) {
  // A lag of 0.3 s would allow kp 3.24 / (4 x 0.64 x 0.3) = 4.2; the raise stops at the
  // vision delay's well-damped gain, pi / (4 x 0.37) = 2.1. A sway whose acceleration the
  // feed-forward half misses is followed about kp / 1.2 = 1.8x closer than with kp_xy,
  // and a stop is not overshot more.
  Params p = trackingOnly(machine.params());
  const StopResponse stiff = stopResponse(p, 0.3, 0.5);
  EXPECT_NEAR(stiff.kp, std::min(stiffestKp(p, 0.3), kMaxDerivedPGain), 0.15);
  EXPECT_LE(stiff.kp, kMaxDerivedPGain);
  EXPECT_NEAR(stiff.kd, 2.0 * p.tracking_damping * std::sqrt(stiff.kp * 0.3) - 1.0, 0.05);
  p.tracking_damping = 0.0;
  const StopResponse soft = stopResponse(p, 0.3, 0.5);
  EXPECT_EQ(soft.kp, p.pid_xy.kp);
  ASSERT_GT(stiff.peak, 0.05);
  EXPECT_LT(stiff.overshoot, 0.05 * stiff.peak);
  EXPECT_LT(stiff.sway_error, 0.75 * soft.sway_error)
      << stiff.sway_error << " vs " << soft.sway_error;
}

TEST_F(StateMachineTest, TheDerivedGainsAreBoundedForStability) {
  Params p = trackingOnly(machine.params());
  p.tracking_damping = 2.0;  // kp would be 0.2, below kp_xy; kd would need 3.4
  const StopResponse overdamped = stopResponse(p, 1.0);
  EXPECT_EQ(overdamped.kp, p.pid_xy.kp);
  EXPECT_EQ(overdamped.kd, 0.8);
  p.tracking_damping = 0.3;  // kp would be 9 at a lag of 1 s: the delay's well-damped gain
  EXPECT_EQ(stopResponse(p, 1.0).kp, kMaxDerivedPGain);
}

TEST_F(StateMachineTest, TrackingLeadsWithTheFiltersAccelerationWhenItHasOne) {
  toTracking();
  world.relative = {0.0, 0.0};
  // pad_estimator carries the pad's acceleration (north 0.5 m/s^2, ENU): it is led by at
  // once.
  world.relative_velocity = {1.0, 0.0};
  world.in.target.acceleration_estimated = true;
  world.in.target.acceleration = {0.0, 0.5};
  const Output out = step(30);  // the command's acceleration limit, not a fit
  EXPECT_NEAR(out.velocity_enu.y(), 0.5 * machine.params().accel_feedforward_s, 0.02);
  // The estimate's axes are ENU whatever the heading: nothing is rotated.
  world.in.pose.yaw = M_PI / 2;
  const Output turned = step(30);
  EXPECT_NEAR(turned.velocity_enu.y(), 0.5 * machine.params().accel_feedforward_s, 0.02);
}

// pad_estimator predicts; the machine does not predict again: a target valid 0.2 s ago
// (within target_timeout_s) is flown where it says, whatever its velocity.
TEST_F(StateMachineTest, TrackingUsesTheEstimateAsItIs) {
  toTracking();
  world.relative = {0.0, 0.0};
  world.target_visible = false;  // the test writes the target itself
  world.estimating = false;
  world.in.target.stamp = world.in.now + kDt - 0.2;
  world.in.target.detection_age = 0.3;
  world.in.target.position = Eigen::Vector3d(0.1, 0.0, -2.0);
  world.in.target.pad_velocity = {0.5, 0.0};
  const Output out = step();
  EXPECT_EQ(out.state, State::kTracking);
  EXPECT_NEAR(out.error_x, 0.1, 1e-9);
  // Older than target_timeout_s: no estimate, the tag is lost.
  world.in.target.stamp = world.in.now + kDt - machine.params().target_timeout_s - 0.05;
  EXPECT_EQ(step().reason, "tag_lost");
}

TEST_F(StateMachineTest, DescentRateIsScheduledByHeight) {
  toDescending();
  const Params& p = machine.params();
  world.relative = {0.0, 0.0};
  world.height = 1.6;
  Output out = step(30);
  EXPECT_NEAR(out.velocity_enu.z(), -(p.descent_rate_min + p.descent_rate_per_m * 1.6), 1e-6);
  world.height = 0.6;
  out = step(30);
  EXPECT_NEAR(out.velocity_enu.z(), -(p.descent_rate_min + p.descent_rate_per_m * 0.6), 1e-6);
}

TEST_F(StateMachineTest, DescentToleranceTightensWithHeight) {
  // The same 12 cm error is fine at 1.5 m (exit at 0.19 m) but sends the vehicle
  // back at 0.5 m (exit at 0.11 m).
  toDescending();
  world.height = 1.5;
  world.relative = {0.12, 0.0};
  EXPECT_EQ(step(3).state, State::kDescending);
  world.height = 0.5;
  Output out = step(11);  // descent_exit_s + a tick
  EXPECT_EQ(out.state, State::kTracking);
  EXPECT_EQ(out.reason, "error_grew");
  // TRACKING then holds the height it was at instead of climbing back to h.
  world.relative = {0.0, 0.0};
  out = step(6);
  EXPECT_EQ(out.state, State::kTracking);
  EXPECT_NEAR(out.velocity_enu.z(), 0.0, 1e-6);
}

TEST_F(StateMachineTest, DescentSlowsBeforeItAborts) {
  toDescending();
  world.height = 1.0;
  world.relative = {0.0, 0.0};
  const double full = step(30).velocity_enu.z();
  // tol(1.0) = 0.1, exit at 0.15: at 0.125 the rate is halved.
  world.relative = {0.125, 0.0};
  const double half = step(30).velocity_enu.z();
  EXPECT_NEAR(half, full / 2, 1e-3);
}

// The height is the estimator's (it fuses the rangefinder): none without an estimate.
TEST_F(StateMachineTest, TheHeightIsTheEstimatorsAndUnknownWithoutOne) {
  toTracking();
  world.height = 1.7;
  EXPECT_NEAR(step().height, 1.7, 1e-9);
  world.in.target.height_valid = false;
  world.target_visible = false;
  world.estimating = false;
  EXPECT_TRUE(std::isnan(step(int(machine.params().target_timeout_s / kDt) + 2).height));
}

TEST_F(StateMachineTest, VispPbvsControllerLandsTheSameWay) {
  Params p = testParams();
  p.controller = ControllerType::kVispPbvs;
  machine.setParams(p);
  toTracking();
  world.relative = {1.0, 0.0};
  const Output out = step(30);
  EXPECT_GT(out.velocity_enu.x(), 0.5);  // towards the pad
  world.relative = {0.02, 0.0};
  EXPECT_EQ(stepUntil(State::kDescending, 30).state, State::kDescending);
}

TEST_F(StateMachineTest, GarbageInputsNeverGiveOutOfLimitCommands) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  std::bernoulli_distribution coin(0.1);
  toTracking();
  for (int k = 0; k < 3000; ++k) {
    world.relative = {u(rng), u(rng)};
    world.height = coin(rng) ? NAN : std::abs(u(rng));
    world.target_visible = !coin(rng);
    world.in.velocity.velocity = Eigen::Vector3d(u(rng), coin(rng) ? INFINITY : u(rng), u(rng));
    world.relative_velocity = {u(rng), u(rng)};
    world.in.pose.yaw = u(rng);
    if (coin(rng)) world.in.autopilot.mode = "POSCTL";
    step();  // check() asserts finiteness, saturation and slew on every tick
    if (!isActive(machine.state())) {
      world.in.autopilot.mode = "OFFBOARD";
      start();
    }
  }
}

TEST(Params, DefaultsAreValidAndBadValuesNamed) {
  EXPECT_EQ(validate(Params()), "");
  Params p;
  p.touch_height = 5.0;
  EXPECT_NE(validate(p).find("touch_height"), std::string::npos);
  p = Params();
  p.pid_xy.kp = -1.0;
  EXPECT_NE(validate(p).find("kp_xy"), std::string::npos);
  p = Params();
  p.max_accel = NAN;
  EXPECT_NE(validate(p).find("max_accel"), std::string::npos);
  p = Params();
  p.stale_grace_s = -0.1;
  EXPECT_NE(validate(p).find("stale_grace_s"), std::string::npos);
  bool ok = true;
  parseControllerType("lqr", &ok);
  EXPECT_FALSE(ok);
}

}  // namespace
}  // namespace landing_fsm

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
