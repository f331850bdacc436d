// Every tunable of the landing state machine and its controllers, in SI units.
// Defaults here are the documented defaults (config/landing_fsm.yaml mirrors them).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "landing_fsm/types.h"

namespace landing_fsm {

// The latency of the whole vision loop (camera exposure to the autopilot acting on
// the setpoint), 0.37 s in the paper (Zhao et al. 2017). A proportional position
// loop that commands velocity, u = kp e, around a delay tau has the open loop
// kp e^(-s tau) / s: its crossover is at w = kp with phase -pi/2 - kp tau, so it is
// unstable for kp > pi / (2 tau) = 4.25 1/s. Every P-type gain acting on vision or
// on a delayed height (kp_xy, kp_z, uwb_kp_z, the PBVS gains) is bounded by 4.2.
constexpr double kLoopLatencyS = 0.37;
constexpr double kMaxPGain = 4.2;  // < pi / (2 * kLoopLatencyS) = 4.245
// The well-damped gain of that loop, pi / (4 tau) = 2.1: a phase margin of 45 deg. The
// gain derived from the vehicle's response stops here: its model (the vehicle's lag,
// the latency predicted away) holds only as far as the prediction does, and at the
// stability bound a stiff vehicle followed every error of the estimate (narrow_camera_sway
// at kp 4.2: radial mean 10.0 cm against 6.25 at kp_xy, docs/results.md 2026-12-24).
constexpr double kMaxDerivedPGain = M_PI / (4.0 * kLoopLatencyS);
static_assert(kMaxPGain < M_PI / (2.0 * kLoopLatencyS), "P gain bound above the delay limit");
static_assert(kMaxDerivedPGain < kMaxPGain, "derived gain beyond the range kp_xy is checked in");

// Gains and limits of one PID axis (paper eq. 21-22, plus the practical additions).
struct PidGains {
  double kp = 0.0;              // (m/s)/m
  double ki = 0.0;              // (m/s)/(m s)
  double kd = 0.0;              // (m/s)/(m/s)
  double integral_limit = 0.0;  // m/s, |ki * integral| never exceeds this (anti-windup)
  double output_limit = 0.0;    // m/s, |u| limit of this axis
  double d_filter_tau = 0.0;    // s, time constant of the derivative's low-pass (0 = none)
  // m, integrate only while |e| is inside this zone ("integral separation"): the
  // large errors of the approach must not charge an integral that the pad-velocity
  // feed-forward makes unnecessary and that would then bias the landing point.
  double integral_zone = 1e9;
};

enum class ControllerType { kPid, kVispPbvs };

// What the machine does once the retries are spent (~retries_spent_action).
enum class RetriesSpentAction {
  kFollow,  // FOLLOW: follow the pad on UWB at the search height (the operator decides)
  kHold,    // HOLD: hover in place
  kLand,    // HOLD and request the autopilot's own landing in place (~land_mode)
};

struct Params {
  // Handshake with the autopilot.
  bool arm_on_start = false;               // request arming after start
  std::string offboard_mode = "OFFBOARD";  // custom_mode for mavros/set_mode
  double stream_before_request_s = 1.0;    // s of setpoints streamed before the first request
  double request_retry_s = 1.0;            // s between repeated service requests
  double handshake_timeout_s = 10.0;       // s to reach OFFBOARD (and armed) after start

  // Input staleness (age = now - stamp).
  double target_timeout_s = 0.5;  // s, older pad_estimator/target messages: no estimate
  // s, detection age above which the tag counts as lost; it includes the camera
  // latency (0.37 s in the paper) and must ride over a missed frame or two at 8 Hz
  double target_max_age_s = 1.2;
  // s, pad_estimator's last fused UWB fix (LandingTarget.uwb_age): older, UWB is stale
  double uwb_timeout_s = 1.0;
  // s, after its timeout a stale UWB fix (in UWB_GUIDANCE and FOLLOW) or local
  // pose / velocity (any active state) first hovers in place (zero horizontal
  // velocity) this long, resuming when fresh; only then HOLD. A node that falls
  // behind for a moment must not end the mission (0 = HOLD at once)
  double stale_grace_s = 2.0;
  double pose_timeout_s = 0.5;      // s, mavros/local_position/pose
  double velocity_timeout_s = 0.5;  // s, mavros/local_position/velocity_local
  double state_timeout_s = 3.0;     // s, mavros/state

  // UWB guidance.
  double cruise_height = 3.0;        // m above the pad
  double uwb_max_speed = 1.5;        // m/s horizontal
  double uwb_slowdown_radius = 2.0;  // m, speed falls linearly to 0 inside this radius
  double uwb_kp_z = 0.8;             // (m/s)/m, height hold gain

  // Tracking (paper eq. 20-22) and descent.
  ControllerType controller = ControllerType::kPid;
  PidGains pid_xy{1.2, 0.3, 0.05, 0.3, 2.5, 0.1, 0.05};
  PidGains pid_z{1.0, 0.0, 0.0, 0.0, 1.0, 0.1, 0.3};
  double pbvs_gain_zero = 2.0;    // 1/s, vpAdaptiveGain at zero error
  double pbvs_gain_inf = 0.8;     // 1/s, vpAdaptiveGain at large error
  double pbvs_gain_slope = 8.0;   // gain slope at zero error
  double feedforward_gain = 1.0;  // fraction of the pad's estimated velocity fed forward
  // Identify the vehicle's velocity response (first-order lag + dead time) online and
  // lead the pad by tau + dead time; accel_feedforward_s is the lead until identified.
  bool identify_response = true;
  // s, lead of the velocity feed-forward: the pad's acceleration (tag_servo's filter
  // state, else fitted over 2 s of its velocity estimate) times this is added, so a
  // pad on a curve is followed with the velocity it will have once the vehicle's
  // velocity loop responds (0 = off)
  double accel_feedforward_s = 0.3;
  // Damping ratio the horizontal PID keeps with the identified response (T = tau + dead
  // time): once the response is identified, kp_xy is raised to the stiffest gain this
  // damping allows, (1 + 0.8)^2 / (4 zeta^2 T) (at most kMaxDerivedPGain, 2.1), and kd_xy to
  // 2 zeta sqrt(kp T) - 1 (at most 0.8, kMaxDerivedKd); neither is ever lowered (0 = off:
  // kp_xy and kd_xy as configured). With a first-order lag the error obeys
  // T s^2 + (1 + kd) s + kp = 0, and an acceleration a the feed-forward misses leaves an
  // offset T a / kp: kp_xy 1.2 at tau 1 s alone has zeta 0.48 and overshoots a static pad
  // by a fifth (docs/results.md, 2026-12-22); at tau 0.6 s it trails a swaying pad by
  // 8-10 cm where the derived 2.1 halves that (docs/results.md, 2026-12-24).
  double tracking_damping = 0.8;
  // s, low-pass T of the velocity-disturbance observer on the identified response: the
  // gust the autopilot has not rejected is taken off the command (0 = off). Faster
  // rejects more of a gust but feeds back what the first-order model misses (at 0.2 s,
  // an unmodelled tilt lag doubled paper.yaml's landing error; docs/results.md)
  double disturbance_observer_tau_s = 0.3;
  double disturbance_limit = 0.5;  // m/s, bound of the disturbance taken off
  // s, low-pass T of the observer when the IMU's acceleration is fresh: the derivative
  // is measured, not taken from the noisy velocity, so it can be faster (0 = velocity
  // only). Used only while disturbance_observer_tau_s > 0.
  double disturbance_accel_tau_s = 0.1;
  // s, 1 / crossover of the velocity-accelerometer complementary filter: the velocity
  // estimate below it, the accelerometer above it, whose bias (attitude error) it removes.
  double disturbance_accel_crossover_s = 1.0;
  double hover_height = 2.0;            // m, h of eq. 20
  double track_tolerance = 0.15;        // m, |e_xy| to start descending
  double track_height_tolerance = 0.3;  // m, |height - hover| to start descending
  double track_dwell_s = 1.0;           // s |e_xy| must stay inside the tolerance
  // TRACKING that has not aligned after track_dwell_s + (its approach) + this many
  // response times (tau + dead time) gives up and retries (align_timeout).
  double align_settle_responses = 20.0;
  double descent_rate_min = 0.2;          // m/s, at height 0
  double descent_rate_per_m = 0.25;       // (m/s)/m, rate = min + per_m * height
  double descent_rate_max = 0.6;          // m/s
  double descent_tolerance_min = 0.05;    // m, tolerance at height 0
  double descent_tolerance_per_m = 0.05;  // m/m, tolerance = min + per_m * height
  double descent_exit_factor = 1.5;       // back to TRACKING when |e_xy| > factor * tolerance ...
  double descent_exit_s = 0.3;  // s ... for this long (a jump of the estimate is not a drift)

  // Touchdown.
  double touch_height = 0.4;    // m, h_touch: below it (or tag lost below it) -> TOUCHDOWN
  double touchdown_rate = 0.3;  // m/s descent during touchdown, least one below blind_height
  // m, disarm at or below this height ... (just above what the rangefinder or the
  // tag reads with the vehicle standing on the pad: the sim's gear puts it at 0.1 m)
  double disarm_height = 0.12;
  double disarm_max_error = 0.12;     // m ... with |e_xy| below this ...
  double disarm_max_rel_speed = 0.3;  // m/s ... and relative horizontal speed below this
  double touchdown_max_error = 0.2;   // m, larger dead-reckoned error -> retry
  // m, a rise of the rangefinder's range between two consecutive samples beyond the
  // vehicle's own climb, while DESCENDING / TOUCHDOWN: the beam went over the pad's edge
  // to the ground below a raised pad, the vehicle is no longer over it -> retry (0 = off)
  double pad_edge_drop = 0.15;
  double touchdown_timeout_s = 4.0;  // s without a safe disarm -> retry
  double landed_speed = 0.05;        // m/s, |vz| below this while descending = on the pad
  double landed_time_s = 0.3;        // s the vehicle must stay still to count as landed
  double disarm_timeout_s = 3.0;     // s after the first disarm request before HOLD
  int max_retries = 3;               // fallbacks to UWB_GUIDANCE before the action below
  RetriesSpentAction retries_spent_action = RetriesSpentAction::kFollow;
  std::string land_mode = "AUTO.LAND";  // custom_mode of the autopilot's landing in place
  double follow_timeout_s = 300.0;      // s FOLLOW lasts before HOLD (the operator decides)
  // s in UWB_GUIDANCE over the pad (inside the camera's footprint at the search height)
  // without a detection before a retry (tag_not_found)
  double acquire_timeout_s = 20.0;

  // HOLD.
  double hold_climb_rate = 0.0;  // m/s climb in HOLD (0 = height hold)
  double hold_climb_s = 2.0;     // s the climb lasts

  // Command limits (applied to every law and state).
  double max_horizontal_speed = 2.5;  // m/s, norm of the xy command
  double max_up_speed = 1.0;          // m/s
  double max_down_speed = 1.0;        // m/s
  double max_accel = 3.0;             // m/s^2, slew limit of the command vector
};

// The physically meaningful range of one parameter, in the unit of its key. Every
// numeric parameter (incl. the ROS layer's ~rate_hz) has one; validate() enforces
// them at start-up and at every dynamic_reconfigure request, and the cfg and
// config/landing_fsm.yaml quote them (a test compares the three).
struct ParamRange {
  const char* key;   // the ~private parameter name
  double min, max;   // inclusive
  const char* unit;  // e.g. "m/s", "(m/s)/m"; "" for a plain number
  const char* why;   // where the bounds come from
};

// Every range, in the order of config/landing_fsm.yaml.
const std::vector<ParamRange>& paramRanges();
// nullptr for a key without a range (strings, bools).
const ParamRange* findParamRange(const std::string& key);
// "[min, max] unit", as the cfg descriptions and the yaml comments write it.
std::string rangeText(const ParamRange& range);
// Empty when `value` lies in the range of `key`, else the message validate() gives:
// key, value, range, unit and why. A key without a range is a programming error.
std::string checkRange(const std::string& key, double value);

// The value of a ranged Params field by its key (false: no such field in Params,
// e.g. rate_hz). For generic checks and tests; the state machine reads the fields.
bool getParam(const Params& params, const std::string& key, double* value);
bool setParam(Params* params, const std::string& key, double value);
// Keys whose values differ between `a` and `b` (ranged numeric fields only).
std::vector<std::string> changedParams(const Params& a, const Params& b);

// Empty when valid, else a message naming the first bad key (its value, range and
// unit), or the first violated relation between two keys.
std::string validate(const Params& params);

ControllerType parseControllerType(const std::string& name, bool* ok);
RetriesSpentAction parseRetriesSpentAction(const std::string& name, bool* ok);
const char* retriesSpentActionName(RetriesSpentAction action);

// When dynamic_reconfigure may change the parameters in force (~reconfigure_lock):
// kNone always; kDescent not in DESCENDING / TOUCHDOWN (the last metres, where a
// changed gain or limit acts before anyone can react); kFlight not while the stack
// may be flying the vehicle: every active state and HOLD (HOLD may be hovering in
// OFFBOARD on our setpoints). IDLE and DONE are always open.
enum class ReconfigureLock { kNone, kDescent, kFlight };
ReconfigureLock parseReconfigureLock(const std::string& name, bool* ok);
const char* reconfigureLockName(ReconfigureLock lock);
bool reconfigureAllowed(ReconfigureLock lock, State state);

}  // namespace landing_fsm
