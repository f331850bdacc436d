#include "landing_fsm/params.h"

#include <cmath>
#include <sstream>

namespace landing_fsm {

namespace {

class Checker {
 public:
  // Records the first violation only: one clear message beats a list.
  void positive(const char* name, double v) { check(name, v, std::isfinite(v) && v > 0.0, "> 0"); }
  void nonNegative(const char* name, double v) {
    check(name, v, std::isfinite(v) && v >= 0.0, ">= 0");
  }
  void gains(const char* prefix, const PidGains& g) {
    const std::string p(prefix);
    nonNegative((p + "kp").c_str(), g.kp);
    nonNegative((p + "ki").c_str(), g.ki);
    nonNegative((p + "kd").c_str(), g.kd);
    nonNegative((p + "integral_limit").c_str(), g.integral_limit);
    positive((p + "output_limit").c_str(), g.output_limit);
    nonNegative((p + "d_filter_tau").c_str(), g.d_filter_tau);
    positive((p + "integral_zone").c_str(), g.integral_zone);
  }
  void require(bool ok, const std::string& message) {
    if (!ok && error_.empty()) error_ = message;
  }
  const std::string& error() const { return error_; }

 private:
  void check(const std::string& name, double v, bool ok, const char* rule) {
    if (ok || !error_.empty()) return;
    std::ostringstream s;
    s << name << " = " << v << " must be " << rule;
    error_ = s.str();
  }
  std::string error_;
};

}  // namespace

std::string validate(const Params& p) {
  Checker c;
  c.require(!p.offboard_mode.empty(), "offboard_mode must not be empty");
  c.nonNegative("stream_before_request_s", p.stream_before_request_s);
  c.positive("request_retry_s", p.request_retry_s);
  c.positive("handshake_timeout_s", p.handshake_timeout_s);
  c.positive("target_timeout_s", p.target_timeout_s);
  c.positive("target_max_age_s", p.target_max_age_s);
  c.nonNegative("max_prediction_s", p.max_prediction_s);
  c.positive("uwb_timeout_s", p.uwb_timeout_s);
  c.nonNegative("stale_grace_s", p.stale_grace_s);
  c.positive("pose_timeout_s", p.pose_timeout_s);
  c.positive("velocity_timeout_s", p.velocity_timeout_s);
  c.positive("state_timeout_s", p.state_timeout_s);
  c.positive("rangefinder_timeout_s", p.rangefinder_timeout_s);
  c.positive("cruise_height", p.cruise_height);
  c.positive("uwb_max_speed", p.uwb_max_speed);
  c.positive("uwb_slowdown_radius", p.uwb_slowdown_radius);
  c.nonNegative("uwb_kp_z", p.uwb_kp_z);
  c.gains("pid_xy_", p.pid_xy);
  c.gains("pid_z_", p.pid_z);
  c.positive("pbvs_gain_zero", p.pbvs_gain_zero);
  c.positive("pbvs_gain_inf", p.pbvs_gain_inf);
  c.positive("pbvs_gain_slope", p.pbvs_gain_slope);
  c.require(p.pbvs_gain_zero >= p.pbvs_gain_inf, "pbvs_gain_zero must be >= pbvs_gain_inf");
  c.nonNegative("feedforward_gain", p.feedforward_gain);
  c.nonNegative("accel_feedforward_s", p.accel_feedforward_s);
  c.positive("hover_height", p.hover_height);
  c.positive("track_tolerance", p.track_tolerance);
  c.positive("track_height_tolerance", p.track_height_tolerance);
  c.nonNegative("track_dwell_s", p.track_dwell_s);
  c.positive("descent_rate_min", p.descent_rate_min);
  c.nonNegative("descent_rate_per_m", p.descent_rate_per_m);
  c.positive("descent_rate_max", p.descent_rate_max);
  c.require(p.descent_rate_max >= p.descent_rate_min,
            "descent_rate_max must be >= descent_rate_min");
  c.positive("descent_tolerance_min", p.descent_tolerance_min);
  c.nonNegative("descent_tolerance_per_m", p.descent_tolerance_per_m);
  c.require(p.descent_exit_factor >= 1.0, "descent_exit_factor must be >= 1");
  c.nonNegative("descent_exit_s", p.descent_exit_s);
  c.positive("touch_height", p.touch_height);
  c.require(p.touch_height < p.hover_height, "touch_height must be below hover_height");
  c.require(p.hover_height <= p.cruise_height, "hover_height must not exceed cruise_height");
  c.positive("touchdown_rate", p.touchdown_rate);
  c.nonNegative("disarm_height", p.disarm_height);
  c.require(p.disarm_height < p.touch_height, "disarm_height must be below touch_height");
  c.positive("disarm_max_error", p.disarm_max_error);
  c.positive("disarm_max_rel_speed", p.disarm_max_rel_speed);
  c.positive("touchdown_max_error", p.touchdown_max_error);
  c.positive("touchdown_timeout_s", p.touchdown_timeout_s);
  c.positive("landed_speed", p.landed_speed);
  c.positive("landed_time_s", p.landed_time_s);
  c.positive("disarm_timeout_s", p.disarm_timeout_s);
  c.nonNegative("hold_climb_rate", p.hold_climb_rate);
  c.nonNegative("hold_climb_s", p.hold_climb_s);
  c.positive("max_horizontal_speed", p.max_horizontal_speed);
  c.positive("max_up_speed", p.max_up_speed);
  c.positive("max_down_speed", p.max_down_speed);
  c.positive("max_accel", p.max_accel);
  c.require(p.hold_climb_rate <= p.max_up_speed, "hold_climb_rate must not exceed max_up_speed");
  c.require(p.touchdown_rate <= p.max_down_speed, "touchdown_rate must not exceed max_down_speed");
  return c.error();
}

ControllerType parseControllerType(const std::string& name, bool* ok) {
  *ok = true;
  if (name == "pid") return ControllerType::kPid;
  if (name == "visp_pbvs") return ControllerType::kVispPbvs;
  *ok = false;
  return ControllerType::kPid;
}

}  // namespace landing_fsm
