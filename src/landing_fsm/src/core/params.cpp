#include "landing_fsm/params.h"

#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

namespace landing_fsm {

namespace {

// One row per key: range (inclusive), unit, where the bounds come from. The order
// follows config/landing_fsm.yaml.
const std::vector<ParamRange> kRanges = {
    // ROS layer.
    {"rate_hz", 20.0, 200.0, "Hz",
     "the stack streams setpoints at >= 20 Hz (PX4 leaves OFFBOARD after 0.5 s without one); "
     "above 200 Hz no input is newer"},
    // Handshake.
    {"stream_before_request_s", 0.0, 10.0, "s",
     "PX4 accepts OFFBOARD only with a live stream (~1 s is plenty); longer is a typo"},
    {"request_retry_s", 0.1, 10.0, "s",
     "faster than 10 Hz floods mavros' command link; slower than 10 s never converges"},
    {"handshake_timeout_s", 1.0, 120.0, "s", "a mode switch takes < 1 s; 2 min is a stale start"},
    // Staleness.
    {"target_timeout_s", 0.05, 5.0, "s",
     "below a 20 Hz camera period every gap is a loss; a 5 s old pad is metres away"},
    {"target_max_age_s", 0.1, 5.0, "s",
     "must exceed the camera latency (0.37 s in the paper); 5 s old detections are useless"},
    {"uwb_timeout_s", 0.05, 10.0, "s", "UWB fixes come at ~10 Hz"},
    {"stale_grace_s", 0.0, 10.0, "s",
     "hovering on the autopilot's own estimate drifts; 10 s is the most worth waiting"},
    {"pose_timeout_s", 0.02, 5.0, "s", "mavros local position comes at 30-50 Hz"},
    {"velocity_timeout_s", 0.02, 5.0, "s", "mavros local velocity comes at 30-50 Hz"},
    {"state_timeout_s", 1.5, 30.0, "s",
     "mavros/state follows the 1 Hz heartbeat: below 1.5 s one late heartbeat is a failsafe"},
    // UWB guidance.
    {"cruise_height", 0.5, 20.0, "m",
     "above 20 m a 0.38 m tag spans < 8 px on a 640 px 80 deg camera, below what AprilTag "
     "decodes"},
    {"uwb_max_speed", 0.05, 15.0, "m/s", "a multirotor's horizontal speed limit is ~15 m/s"},
    {"uwb_slowdown_radius", 0.1, 50.0, "m", "UWB anchor fields span tens of metres"},
    {"uwb_kp_z", 0.0, kMaxPGain, "(m/s)/m",
     "P loop on a delayed height: unstable above pi/(2 tau) = 4.2 with tau = 0.37 s"},
    // Tracking PID (paper eq. 21-22).
    {"kp_xy", 0.0, kMaxPGain, "(m/s)/m",
     "P loop with the 0.37 s vision latency tau is unstable above pi/(2 tau) = 4.2"},
    {"ki_xy", 0.0, 1.5, "(m/s)/(m s)",
     "the PI zero ki/kp must stay 3x below the crossover kp: ki <= kp^2/3 = 1.5 at the "
     "well-damped kp = pi/(4 tau) = 2.1"},
    {"kd_xy", 0.0, 0.5, "s",
     "feeds the measured velocity back through the delay: kd < 1 is stable for any vehicle "
     "response (small gain), 0.5 keeps a margin of 2"},
    {"integral_limit_xy", 0.0, 5.0, "m/s", "the integral only trims a bias; <= output_limit_xy"},
    {"output_limit_xy", 0.05, 15.0, "m/s", "a multirotor's horizontal speed limit is ~15 m/s"},
    {"d_filter_tau_xy", 0.0, 1.0, "s", "a low-pass slower than ~3x the latency removes the D term"},
    {"integral_zone_xy", 0.001, 20.0, "m",
     "wider than the camera footprint at the highest hover (~17 m at 20 m) is no zone"},
    {"kp_z", 0.0, kMaxPGain, "(m/s)/m",
     "P loop on the vision/rangefinder height with up to 0.37 s latency: pi/(2 tau) = 4.2"},
    {"ki_z", 0.0, 1.5, "(m/s)/(m s)", "as ki_xy: ki <= kp^2/3 at kp = pi/(4 tau)"},
    {"kd_z", 0.0, 0.5, "s", "as kd_xy: velocity feedback through the delay, small-gain margin 2"},
    {"integral_limit_z", 0.0, 5.0, "m/s", "the integral only trims a bias; <= output_limit_z"},
    {"output_limit_z", 0.05, 5.0, "m/s", "multirotor climb/descent rates are a few m/s"},
    {"d_filter_tau_z", 0.0, 1.0, "s", "a low-pass slower than ~3x the latency removes the D term"},
    {"integral_zone_z", 0.001, 20.0, "m", "no height error exceeds the 20 m cruise height bound"},
    {"feedforward_gain", 0.0, 1.5, "",
     "1 feeds the pad's own velocity; above 1.5 the feed-forward alone overshoots by half"},
    {"accel_feedforward_s", 0.0, 2.0, "s",
     "the lead covers the velocity loop and filter lag (<= ~1.1 s measured); longer feeds "
     "the fit's noise"},
    {"disturbance_observer_tau_s", 0.0, 5.0, "s",
     "0 is off; gusts correlate over ~2 s, an observer slower than 5 s rejects none of them"},
    {"disturbance_accel_tau_s", 0.0, 5.0, "s",
     "0 is velocity only; as disturbance_observer_tau_s, slower than 5 s rejects no gust"},
    {"disturbance_accel_crossover_s", 0.05, 20.0, "s",
     "below 0.05 s the velocity's noise passes at the control rate; an attitude bias drifts "
     "over tens of seconds, a crossover beyond 20 s no longer follows it"},
    {"disturbance_limit", 0.0, 2.0, "m/s",
     "the autopilot rejects steady wind itself: a residue above 2 m/s is a wrong model"},
    {"tracking_damping", 0.0, 2.0, "",
     "0 is off; above 1 the loop is overdamped and slower for no gain in overshoot"},
    {"pbvs_gain_zero", 0.01, kMaxPGain, "1/s",
     "PBVS is a P loop v = -lambda e: unstable above pi/(2 tau) = 4.2 with tau = 0.37 s"},
    {"pbvs_gain_inf", 0.01, kMaxPGain, "1/s", "as pbvs_gain_zero"},
    {"pbvs_gain_slope", 0.01, 100.0, "1/(s m)",
     "above 100 the gain falls from lambda_0 to lambda_inf within ~1-4 cm, inside the "
     "estimate's noise"},
    // Tracking -> descent.
    {"hover_height", 0.5, 20.0, "m", "as cruise_height: the tag must stay decodable"},
    {"track_tolerance", 0.01, 2.0, "m", "1 cm is the estimate's noise; 2 m is off a pad"},
    {"track_height_tolerance", 0.01, 5.0, "m", "1 cm is the rangefinder's noise"},
    {"track_dwell_s", 0.0, 10.0, "s", "a few camera frames; > 10 s never descends on a moving pad"},
    {"align_settle_responses", 3.0, 200.0, "",
     "a well-damped loop settles in ~4 response times; 200 is minutes of a fast vehicle"},
    {"descent_rate_min", 0.01, 3.0, "m/s",
     "vertical descent above ~2-3 m/s enters the vortex ring state (PX4 MPC_Z_VEL_MAX_DN "
     "1.5)"},
    {"descent_rate_per_m", 0.0, 3.0, "1/s", "a rate schedule, capped by descent_rate_max"},
    {"descent_rate_max", 0.01, 3.0, "m/s", "vortex ring state above ~2-3 m/s vertical descent"},
    {"descent_tolerance_min", 0.005, 1.0, "m", "5 mm is the estimate's noise at the pad"},
    {"descent_tolerance_per_m", 0.0, 1.0, "m/m", "1 m per metre of height is a 45 deg cone"},
    {"descent_exit_factor", 1.0, 5.0, "", "a hysteresis factor"},
    {"descent_exit_s", 0.0, 5.0, "s", "a few camera frames of a jumping estimate"},
    // Touchdown.
    {"touch_height", 0.05, 2.0, "m",
     "the blind final metres: the tag leaves the view below ~0.25 m"},
    {"touchdown_rate", 0.05, 1.5, "m/s",
     "contact at 1.5 m/s equals an 11 cm free drop (PX4 MPC_LAND_SPEED 0.7)"},
    {"disarm_height", 0.0, 1.0, "m", "just above the height read standing on the pad"},
    {"disarm_max_error", 0.005, 1.0, "m", "the pad's half width (1 m pad: 0.5 m)"},
    {"disarm_max_rel_speed", 0.01, 2.0, "m/s", "landing gear slides/tips beyond ~1-2 m/s"},
    {"touchdown_max_error", 0.01, 2.0, "m", "beyond the pad's size the touchdown is unsafe"},
    {"pad_edge_drop", 0.0, 5.0, "m",
     "0 is off; 15x a 1 cm rangefinder's noise, below the height of a pad on a car or trailer"},
    {"touchdown_timeout_s", 0.5, 60.0, "s", "TOUCHDOWN lasts touch_height/touchdown_rate, ~1-3 s"},
    {"landed_speed", 0.005, 0.5, "m/s", "the vertical speed noise of a vehicle at rest"},
    {"landed_time_s", 0.05, 5.0, "s", "a few velocity samples"},
    {"disarm_timeout_s", 0.5, 30.0, "s", "a disarm takes < 1 s"},
    {"max_retries", 0.0, 10.0, "", "each retry flies the whole approach again"},
    {"follow_timeout_s", 0.0, 3600.0, "s", "FOLLOW waits for the operator; an hour is a battery"},
    {"acquire_timeout_s", 1.0, 300.0, "s",
     "a few camera frames find a decodable tag in the footprint; 5 min is a lost mission"},
    // HOLD.
    {"hold_climb_rate", 0.0, 5.0, "m/s", "multirotor climb rates are a few m/s; <= max_up_speed"},
    {"hold_climb_s", 0.0, 30.0, "s", "a climb of at most climb_rate x 30 s"},
    // Command limits.
    {"max_horizontal_speed", 0.05, 15.0, "m/s",
     "a multirotor's horizontal speed limit is ~15 m/s (PX4 MPC_XY_VEL_MAX 12)"},
    {"max_up_speed", 0.05, 5.0, "m/s",
     "multirotor climb rates are a few m/s (PX4 MPC_Z_VEL_MAX_UP 3)"},
    {"max_down_speed", 0.05, 3.0, "m/s",
     "vertical descent above ~2-3 m/s enters the vortex ring state (PX4 MPC_Z_VEL_MAX_DN 1.5)"},
    {"max_accel", 0.1, 9.8, "m/s^2",
     "slew <= 1 g: a horizontal 1 g needs 45 deg of tilt (PX4 MPC_ACC_HOR_MAX 5)"},
};

// The Params field behind each ranged key (rate_hz lives in the ROS layer).
struct Field {
  const char* key;
  std::function<double(const Params&)> get;
  std::function<void(Params&, double)> set;
};

// A ranged double member of Params by its key.
// clang-format off
#define LANDING_FSM_FIELD(key, member) \
  Field{key, [](const Params& p) { return double(p.member); }, \
        [](Params& p, double v) { p.member = v; }}
// clang-format on

const std::vector<Field>& fields() {
  static const std::vector<Field> kFields = {
      LANDING_FSM_FIELD("stream_before_request_s", stream_before_request_s),
      LANDING_FSM_FIELD("request_retry_s", request_retry_s),
      LANDING_FSM_FIELD("handshake_timeout_s", handshake_timeout_s),
      LANDING_FSM_FIELD("target_timeout_s", target_timeout_s),
      LANDING_FSM_FIELD("target_max_age_s", target_max_age_s),
      LANDING_FSM_FIELD("uwb_timeout_s", uwb_timeout_s),
      LANDING_FSM_FIELD("stale_grace_s", stale_grace_s),
      LANDING_FSM_FIELD("pose_timeout_s", pose_timeout_s),
      LANDING_FSM_FIELD("velocity_timeout_s", velocity_timeout_s),
      LANDING_FSM_FIELD("state_timeout_s", state_timeout_s),
      LANDING_FSM_FIELD("cruise_height", cruise_height),
      LANDING_FSM_FIELD("uwb_max_speed", uwb_max_speed),
      LANDING_FSM_FIELD("uwb_slowdown_radius", uwb_slowdown_radius),
      LANDING_FSM_FIELD("uwb_kp_z", uwb_kp_z),
      LANDING_FSM_FIELD("kp_xy", pid_xy.kp),
      LANDING_FSM_FIELD("ki_xy", pid_xy.ki),
      LANDING_FSM_FIELD("kd_xy", pid_xy.kd),
      LANDING_FSM_FIELD("integral_limit_xy", pid_xy.integral_limit),
      LANDING_FSM_FIELD("output_limit_xy", pid_xy.output_limit),
      LANDING_FSM_FIELD("d_filter_tau_xy", pid_xy.d_filter_tau),
      LANDING_FSM_FIELD("integral_zone_xy", pid_xy.integral_zone),
      LANDING_FSM_FIELD("kp_z", pid_z.kp),
      LANDING_FSM_FIELD("ki_z", pid_z.ki),
      LANDING_FSM_FIELD("kd_z", pid_z.kd),
      LANDING_FSM_FIELD("integral_limit_z", pid_z.integral_limit),
      LANDING_FSM_FIELD("output_limit_z", pid_z.output_limit),
      LANDING_FSM_FIELD("d_filter_tau_z", pid_z.d_filter_tau),
      LANDING_FSM_FIELD("integral_zone_z", pid_z.integral_zone),
      LANDING_FSM_FIELD("feedforward_gain", feedforward_gain),
      LANDING_FSM_FIELD("accel_feedforward_s", accel_feedforward_s),
      LANDING_FSM_FIELD("disturbance_observer_tau_s", disturbance_observer_tau_s),
      LANDING_FSM_FIELD("disturbance_limit", disturbance_limit),
      LANDING_FSM_FIELD("disturbance_accel_tau_s", disturbance_accel_tau_s),
      LANDING_FSM_FIELD("disturbance_accel_crossover_s", disturbance_accel_crossover_s),
      LANDING_FSM_FIELD("tracking_damping", tracking_damping),
      LANDING_FSM_FIELD("pbvs_gain_zero", pbvs_gain_zero),
      LANDING_FSM_FIELD("pbvs_gain_inf", pbvs_gain_inf),
      LANDING_FSM_FIELD("pbvs_gain_slope", pbvs_gain_slope),
      LANDING_FSM_FIELD("hover_height", hover_height),
      LANDING_FSM_FIELD("track_tolerance", track_tolerance),
      LANDING_FSM_FIELD("track_height_tolerance", track_height_tolerance),
      LANDING_FSM_FIELD("track_dwell_s", track_dwell_s),
      LANDING_FSM_FIELD("align_settle_responses", align_settle_responses),
      LANDING_FSM_FIELD("descent_rate_min", descent_rate_min),
      LANDING_FSM_FIELD("descent_rate_per_m", descent_rate_per_m),
      LANDING_FSM_FIELD("descent_rate_max", descent_rate_max),
      LANDING_FSM_FIELD("descent_tolerance_min", descent_tolerance_min),
      LANDING_FSM_FIELD("descent_tolerance_per_m", descent_tolerance_per_m),
      LANDING_FSM_FIELD("descent_exit_factor", descent_exit_factor),
      LANDING_FSM_FIELD("descent_exit_s", descent_exit_s),
      LANDING_FSM_FIELD("touch_height", touch_height),
      LANDING_FSM_FIELD("touchdown_rate", touchdown_rate),
      LANDING_FSM_FIELD("disarm_height", disarm_height),
      LANDING_FSM_FIELD("disarm_max_error", disarm_max_error),
      LANDING_FSM_FIELD("disarm_max_rel_speed", disarm_max_rel_speed),
      LANDING_FSM_FIELD("pad_edge_drop", pad_edge_drop),
      LANDING_FSM_FIELD("touchdown_max_error", touchdown_max_error),
      LANDING_FSM_FIELD("touchdown_timeout_s", touchdown_timeout_s),
      LANDING_FSM_FIELD("landed_speed", landed_speed),
      LANDING_FSM_FIELD("landed_time_s", landed_time_s),
      LANDING_FSM_FIELD("disarm_timeout_s", disarm_timeout_s),
      // An int: a fractional value is truncated here, but every source (yaml int,
      // dynamic_reconfigure int_t) is an integer already.
      Field{"max_retries", [](const Params& p) { return double(p.max_retries); },
            [](Params& p, double v) {
              // Out of int's reach (or NaN): a value validate() rejects.
              p.max_retries = std::abs(v) < 1e9 ? static_cast<int>(v)
                                                : (v > 0 ? std::numeric_limits<int>::max()
                                                         : std::numeric_limits<int>::min());
            }},
      LANDING_FSM_FIELD("follow_timeout_s", follow_timeout_s),
      LANDING_FSM_FIELD("acquire_timeout_s", acquire_timeout_s),
      LANDING_FSM_FIELD("hold_climb_rate", hold_climb_rate),
      LANDING_FSM_FIELD("hold_climb_s", hold_climb_s),
      LANDING_FSM_FIELD("max_horizontal_speed", max_horizontal_speed),
      LANDING_FSM_FIELD("max_up_speed", max_up_speed),
      LANDING_FSM_FIELD("max_down_speed", max_down_speed),
      LANDING_FSM_FIELD("max_accel", max_accel),
  };
  return kFields;
}

#undef LANDING_FSM_FIELD

const Field* findField(const std::string& key) {
  for (const Field& f : fields()) {
    if (key == f.key) return &f;
  }
  return nullptr;
}

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Records the first violation only: one clear message beats a list.
class Checker {
 public:
  void range(const char* key, double value) {
    if (error_.empty()) error_ = checkRange(key, value);
  }
  // `ok` or "<a> = <va> must <rule> <b> = <vb>".
  void relation(bool ok, const char* a, double va, const char* rule, const char* b, double vb) {
    if (ok || !error_.empty()) return;
    error_ = std::string(a) + " = " + number(va) + " must " + rule + " " + b + " = " + number(vb);
  }
  void require(bool ok, const std::string& message) {
    if (!ok && error_.empty()) error_ = message;
  }
  const std::string& error() const { return error_; }

 private:
  std::string error_;
};

}  // namespace

const std::vector<ParamRange>& paramRanges() { return kRanges; }

const ParamRange* findParamRange(const std::string& key) {
  for (const ParamRange& r : kRanges) {
    if (key == r.key) return &r;
  }
  return nullptr;
}

std::string rangeText(const ParamRange& r) {
  std::string s = "[" + number(r.min) + ", " + number(r.max) + "]";
  if (*r.unit) s += std::string(" ") + r.unit;
  return s;
}

std::string checkRange(const std::string& key, double value) {
  const ParamRange* r = findParamRange(key);
  if (!r) return key + " has no range (internal error)";
  // Written so that NaN fails too.
  if (value >= r->min && value <= r->max) return "";
  std::string unit = *r->unit ? std::string(" ") + r->unit : std::string();
  return key + " = " + number(value) + unit + " is outside " + rangeText(*r) + " (" + r->why + ")";
}

bool getParam(const Params& params, const std::string& key, double* value) {
  const Field* f = findField(key);
  if (!f) return false;
  *value = f->get(params);
  return true;
}

bool setParam(Params* params, const std::string& key, double value) {
  const Field* f = findField(key);
  if (!f) return false;
  f->set(*params, value);
  return true;
}

std::vector<std::string> changedParams(const Params& a, const Params& b) {
  std::vector<std::string> keys;
  for (const Field& f : fields()) {
    const double va = f.get(a), vb = f.get(b);
    // NaN != NaN: a NaN on either side counts as a change.
    if (!(va == vb)) keys.push_back(f.key);
  }
  return keys;
}

std::string validate(const Params& p) {
  Checker c;
  c.require(!p.offboard_mode.empty(), "offboard_mode must not be empty");
  c.require(!p.land_mode.empty(), "land_mode must not be empty");
  // Every field against its range: the one place the ranges are enforced.
  for (const Field& f : fields()) c.range(f.key, f.get(p));
  // Relations between keys.
  c.relation(p.pid_xy.integral_limit <= p.pid_xy.output_limit, "integral_limit_xy",
             p.pid_xy.integral_limit, "not exceed", "output_limit_xy", p.pid_xy.output_limit);
  c.relation(p.pid_z.integral_limit <= p.pid_z.output_limit, "integral_limit_z",
             p.pid_z.integral_limit, "not exceed", "output_limit_z", p.pid_z.output_limit);
  c.relation(p.pbvs_gain_zero >= p.pbvs_gain_inf, "pbvs_gain_zero", p.pbvs_gain_zero,
             "be >=", "pbvs_gain_inf", p.pbvs_gain_inf);
  c.relation(p.descent_rate_max >= p.descent_rate_min, "descent_rate_max", p.descent_rate_max,
             "be >=", "descent_rate_min", p.descent_rate_min);
  c.relation(p.touch_height < p.hover_height, "touch_height", p.touch_height, "be below",
             "hover_height", p.hover_height);
  c.relation(p.hover_height <= p.cruise_height, "hover_height", p.hover_height, "not exceed",
             "cruise_height", p.cruise_height);
  c.relation(p.disarm_height < p.touch_height, "disarm_height", p.disarm_height, "be below",
             "touch_height", p.touch_height);
  c.relation(p.hold_climb_rate <= p.max_up_speed, "hold_climb_rate", p.hold_climb_rate,
             "not exceed", "max_up_speed", p.max_up_speed);
  c.relation(p.touchdown_rate <= p.max_down_speed, "touchdown_rate", p.touchdown_rate, "not exceed",
             "max_down_speed", p.max_down_speed);
  // The landed test needs a commanded descent that a free vehicle visibly follows.
  c.relation(p.touchdown_rate >= 2.0 * p.landed_speed, "touchdown_rate", p.touchdown_rate,
             "be at least twice", "landed_speed", p.landed_speed);
  return c.error();
}

ControllerType parseControllerType(const std::string& name, bool* ok) {
  *ok = true;
  if (name == "pid") return ControllerType::kPid;
  if (name == "visp_pbvs") return ControllerType::kVispPbvs;
  *ok = false;
  return ControllerType::kPid;
}

RetriesSpentAction parseRetriesSpentAction(const std::string& name, bool* ok) {
  *ok = true;
  if (name == "follow") return RetriesSpentAction::kFollow;
  if (name == "hold") return RetriesSpentAction::kHold;
  if (name == "land") return RetriesSpentAction::kLand;
  *ok = false;
  return RetriesSpentAction::kFollow;
}

const char* retriesSpentActionName(RetriesSpentAction action) {
  switch (action) {
    case RetriesSpentAction::kFollow:
      return "follow";
    case RetriesSpentAction::kHold:
      return "hold";
    case RetriesSpentAction::kLand:
      return "land";
  }
  return "unknown";
}

ReconfigureLock parseReconfigureLock(const std::string& name, bool* ok) {
  *ok = true;
  if (name == "none") return ReconfigureLock::kNone;
  if (name == "descent") return ReconfigureLock::kDescent;
  if (name == "flight") return ReconfigureLock::kFlight;
  *ok = false;
  return ReconfigureLock::kDescent;
}

const char* reconfigureLockName(ReconfigureLock lock) {
  switch (lock) {
    case ReconfigureLock::kNone:
      return "none";
    case ReconfigureLock::kDescent:
      return "descent";
    case ReconfigureLock::kFlight:
      return "flight";
  }
  return "unknown";
}

bool reconfigureAllowed(ReconfigureLock lock, State state) {
  switch (lock) {
    case ReconfigureLock::kNone:
      return true;
    case ReconfigureLock::kDescent:
      return state != State::kDescending && state != State::kTouchdown;
    case ReconfigureLock::kFlight:
      return !isActive(state) && state != State::kHold;
  }
  return false;
}

}  // namespace landing_fsm
