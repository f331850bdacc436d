#include "landing_fsm/ros/ros_params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "landing_common/ros/param.h"

namespace landing_fsm {

namespace {

// The stack's one strict reader (a wrong type is an error, never silently the default,
// and 1.5 is not an int), its error kept in *error: the first one found is reported.
template <typename T>
bool read(const ros::NodeHandle& pnh, const std::string& name, T* value, std::string* error) {
  try {
    landing_common::param::read(pnh, name, value);
    return true;
  } catch (const std::invalid_argument& e) {
    if (error->empty()) *error = e.what();
    return false;
  }
}

}  // namespace

bool loadParams(const ros::NodeHandle& pnh, Params* p, NodeOptions* o, std::string* error) {
  error->clear();
  bool ok = read(pnh, "rate_hz", &o->rate_hz, error);
  ok &= read(pnh, "auto_start", &o->auto_start, error);
  ok &= read(pnh, "control_on_target", &o->control_on_target, error);
  ok &= read(pnh, "frame_id", &o->frame_id, error);

  std::string controller = "pid";
  ok &= read(pnh, "controller", &controller, error);
  bool known = false;
  p->controller = parseControllerType(controller, &known);
  if (!known && error->empty()) *error = "~controller must be pid or visp_pbvs, not " + controller;

  std::string lock = reconfigureLockName(o->reconfigure_lock);
  ok &= read(pnh, "reconfigure_lock", &lock, error);
  o->reconfigure_lock = parseReconfigureLock(lock, &known);
  if (!known && error->empty()) {
    *error = "~reconfigure_lock must be none, descent or flight, not '" + lock + "'";
  }

  std::string action = retriesSpentActionName(p->retries_spent_action);
  ok &= read(pnh, "retries_spent_action", &action, error);
  p->retries_spent_action = parseRetriesSpentAction(action, &known);
  if (!known && error->empty()) {
    *error = "~retries_spent_action must be follow, hold or land, not '" + action + "'";
  }

  ok &= read(pnh, "arm_on_start", &p->arm_on_start, error);
  ok &= read(pnh, "offboard_mode", &p->offboard_mode, error);
  ok &= read(pnh, "stream_before_request_s", &p->stream_before_request_s, error);
  ok &= read(pnh, "request_retry_s", &p->request_retry_s, error);
  ok &= read(pnh, "handshake_timeout_s", &p->handshake_timeout_s, error);
  ok &= read(pnh, "target_timeout_s", &p->target_timeout_s, error);
  ok &= read(pnh, "target_max_age_s", &p->target_max_age_s, error);
  ok &= read(pnh, "uwb_timeout_s", &p->uwb_timeout_s, error);
  ok &= read(pnh, "stale_grace_s", &p->stale_grace_s, error);
  ok &= read(pnh, "pose_timeout_s", &p->pose_timeout_s, error);
  ok &= read(pnh, "velocity_timeout_s", &p->velocity_timeout_s, error);
  ok &= read(pnh, "state_timeout_s", &p->state_timeout_s, error);
  ok &= read(pnh, "landed_speed", &p->landed_speed, error);
  ok &= read(pnh, "landed_time_s", &p->landed_time_s, error);
  ok &= read(pnh, "touchdown_timeout_s", &p->touchdown_timeout_s, error);
  ok &= read(pnh, "disarm_timeout_s", &p->disarm_timeout_s, error);
  ok &= read(pnh, "hold_climb_s", &p->hold_climb_s, error);
  ok &= read(pnh, "identify_response", &p->identify_response, error);
  ok &= read(pnh, "land_mode", &p->land_mode, error);
  ok &= read(pnh, "follow_timeout_s", &p->follow_timeout_s, error);
  ok &= read(pnh, "acquire_timeout_s", &p->acquire_timeout_s, error);
  ok &= read(pnh, "align_settle_responses", &p->align_settle_responses, error);
  ok &= read(pnh, "disturbance_observer_tau_s", &p->disturbance_observer_tau_s, error);
  ok &= read(pnh, "disturbance_limit", &p->disturbance_limit, error);
  ok &= read(pnh, "disturbance_accel_tau_s", &p->disturbance_accel_tau_s, error);
  ok &= read(pnh, "disturbance_accel_crossover_s", &p->disturbance_accel_crossover_s, error);
  ok &= read(pnh, "tracking_damping", &p->tracking_damping, error);
  ok &= read(pnh, "pad_edge_drop", &p->pad_edge_drop, error);

  // Everything dynamic_reconfigure can tune (gains, heights, tolerances, limits) is
  // read through its config mapping, so the two can never disagree on a name.
  LandingFsmConfig config = toConfig(*p);
  for (const auto& param : LandingFsmConfig::__getParamDescriptions__()) {
    if (!pnh.hasParam(param->name)) continue;
    XmlRpc::XmlRpcValue value;
    pnh.getParam(param->name, value);
    // An int_t read as a double would silently keep the default (getParam fails).
    const bool is_int = param->type == "int";
    const bool numeric = value.getType() == XmlRpc::XmlRpcValue::TypeInt ||
                         (!is_int && value.getType() == XmlRpc::XmlRpcValue::TypeDouble);
    if (!numeric) {
      ok = false;
      if (error->empty()) {
        *error = "~" + param->name + (is_int ? " must be an integer" : " must be a number");
      }
    }
  }
  // No clamping: the raw values reach validate() below.
  config.__fromServer__(pnh);
  applyConfig(config, p);

  if (error->empty()) {
    const std::string rate = checkRange("rate_hz", o->rate_hz);
    if (!rate.empty()) *error = rate;
  }
  // The estimate's inputs moved to pad_estimator with the estimate: a key left here would
  // be ignored, so it is refused, naming where it went.
  for (const char* moved : {"pad_static_position", "vision_uwb_gate", "use_rangefinder"}) {
    if (error->empty() && pnh.hasParam(moved)) {
      *error = std::string("~") + moved +
               " is pad_estimator's now (the estimate's inputs and gates are its own): set it "
               "there (pad_static_position, uwb_bias_std, use_rangefinder)";
    }
  }
  if (error->empty()) *error = validate(*p);
  return error->empty();
}

void applyConfig(const LandingFsmConfig& c, Params* p) {
  p->pid_xy = PidGains{c.kp_xy,           c.ki_xy,           c.kd_xy,           c.integral_limit_xy,
                       c.output_limit_xy, c.d_filter_tau_xy, c.integral_zone_xy};
  p->pid_z = PidGains{c.kp_z,           c.ki_z,           c.kd_z,           c.integral_limit_z,
                      c.output_limit_z, c.d_filter_tau_z, c.integral_zone_z};
  p->feedforward_gain = c.feedforward_gain;
  p->accel_feedforward_s = c.accel_feedforward_s;
  p->pbvs_gain_zero = c.pbvs_gain_zero;
  p->pbvs_gain_inf = c.pbvs_gain_inf;
  p->pbvs_gain_slope = c.pbvs_gain_slope;
  p->cruise_height = c.cruise_height;
  p->uwb_max_speed = c.uwb_max_speed;
  p->uwb_slowdown_radius = c.uwb_slowdown_radius;
  p->uwb_kp_z = c.uwb_kp_z;
  p->hover_height = c.hover_height;
  p->track_tolerance = c.track_tolerance;
  p->track_height_tolerance = c.track_height_tolerance;
  p->track_dwell_s = c.track_dwell_s;
  p->descent_rate_min = c.descent_rate_min;
  p->descent_rate_per_m = c.descent_rate_per_m;
  p->descent_rate_max = c.descent_rate_max;
  p->descent_tolerance_min = c.descent_tolerance_min;
  p->descent_tolerance_per_m = c.descent_tolerance_per_m;
  p->descent_exit_factor = c.descent_exit_factor;
  p->descent_exit_s = c.descent_exit_s;
  p->touch_height = c.touch_height;
  p->touchdown_rate = c.touchdown_rate;
  p->disarm_height = c.disarm_height;
  p->disarm_max_error = c.disarm_max_error;
  p->disarm_max_rel_speed = c.disarm_max_rel_speed;
  p->touchdown_max_error = c.touchdown_max_error;
  p->max_retries = c.max_retries;  // validate() rejects a negative count
  p->max_horizontal_speed = c.max_horizontal_speed;
  p->max_up_speed = c.max_up_speed;
  p->max_down_speed = c.max_down_speed;
  p->max_accel = c.max_accel;
  p->hold_climb_rate = c.hold_climb_rate;
}

LandingFsmConfig toConfig(const Params& p) {
  LandingFsmConfig c = LandingFsmConfig::__getDefault__();
  c.kp_xy = p.pid_xy.kp;
  c.ki_xy = p.pid_xy.ki;
  c.kd_xy = p.pid_xy.kd;
  c.integral_limit_xy = p.pid_xy.integral_limit;
  c.output_limit_xy = p.pid_xy.output_limit;
  c.d_filter_tau_xy = p.pid_xy.d_filter_tau;
  c.integral_zone_xy = p.pid_xy.integral_zone;
  c.kp_z = p.pid_z.kp;
  c.ki_z = p.pid_z.ki;
  c.kd_z = p.pid_z.kd;
  c.integral_limit_z = p.pid_z.integral_limit;
  c.output_limit_z = p.pid_z.output_limit;
  c.d_filter_tau_z = p.pid_z.d_filter_tau;
  c.integral_zone_z = p.pid_z.integral_zone;
  c.feedforward_gain = p.feedforward_gain;
  c.accel_feedforward_s = p.accel_feedforward_s;
  c.pbvs_gain_zero = p.pbvs_gain_zero;
  c.pbvs_gain_inf = p.pbvs_gain_inf;
  c.pbvs_gain_slope = p.pbvs_gain_slope;
  c.cruise_height = p.cruise_height;
  c.uwb_max_speed = p.uwb_max_speed;
  c.uwb_slowdown_radius = p.uwb_slowdown_radius;
  c.uwb_kp_z = p.uwb_kp_z;
  c.hover_height = p.hover_height;
  c.track_tolerance = p.track_tolerance;
  c.track_height_tolerance = p.track_height_tolerance;
  c.track_dwell_s = p.track_dwell_s;
  c.descent_rate_min = p.descent_rate_min;
  c.descent_rate_per_m = p.descent_rate_per_m;
  c.descent_rate_max = p.descent_rate_max;
  c.descent_tolerance_min = p.descent_tolerance_min;
  c.descent_tolerance_per_m = p.descent_tolerance_per_m;
  c.descent_exit_factor = p.descent_exit_factor;
  c.descent_exit_s = p.descent_exit_s;
  c.touch_height = p.touch_height;
  c.touchdown_rate = p.touchdown_rate;
  c.disarm_height = p.disarm_height;
  c.disarm_max_error = p.disarm_max_error;
  c.disarm_max_rel_speed = p.disarm_max_rel_speed;
  c.touchdown_max_error = p.touchdown_max_error;
  c.max_retries = p.max_retries;
  c.max_horizontal_speed = p.max_horizontal_speed;
  c.max_up_speed = p.max_up_speed;
  c.max_down_speed = p.max_down_speed;
  c.max_accel = p.max_accel;
  c.hold_climb_rate = p.hold_climb_rate;
  return c;
}

}  // namespace landing_fsm
