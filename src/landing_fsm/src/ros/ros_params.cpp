#include "landing_fsm/ros/ros_params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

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

namespace {

// The table of what dynamic_reconfigure tunes: each LandingFsm.cfg name (the order of the
// cfg) and the Params member it sets. Names, defaults, ranges and docs are the cfg's (its
// defaults equal Params', test_landing_fsm_params); ints are max_retries alone.
using DoubleMember = double& (*)(Params&);
const std::vector<std::pair<const char*, DoubleMember>>& tunableDoubles() {
  static const std::vector<std::pair<const char*, DoubleMember>> table = {
      {"kp_xy", [](Params& p) -> double& { return p.pid_xy.kp; }},
      {"ki_xy", [](Params& p) -> double& { return p.pid_xy.ki; }},
      {"kd_xy", [](Params& p) -> double& { return p.pid_xy.kd; }},
      {"integral_limit_xy", [](Params& p) -> double& { return p.pid_xy.integral_limit; }},
      {"output_limit_xy", [](Params& p) -> double& { return p.pid_xy.output_limit; }},
      {"d_filter_tau_xy", [](Params& p) -> double& { return p.pid_xy.d_filter_tau; }},
      {"integral_zone_xy", [](Params& p) -> double& { return p.pid_xy.integral_zone; }},
      {"kp_z", [](Params& p) -> double& { return p.pid_z.kp; }},
      {"ki_z", [](Params& p) -> double& { return p.pid_z.ki; }},
      {"kd_z", [](Params& p) -> double& { return p.pid_z.kd; }},
      {"integral_limit_z", [](Params& p) -> double& { return p.pid_z.integral_limit; }},
      {"output_limit_z", [](Params& p) -> double& { return p.pid_z.output_limit; }},
      {"d_filter_tau_z", [](Params& p) -> double& { return p.pid_z.d_filter_tau; }},
      {"integral_zone_z", [](Params& p) -> double& { return p.pid_z.integral_zone; }},
      {"feedforward_gain", [](Params& p) -> double& { return p.feedforward_gain; }},
      {"accel_feedforward_s", [](Params& p) -> double& { return p.accel_feedforward_s; }},
      {"pbvs_gain_zero", [](Params& p) -> double& { return p.pbvs_gain_zero; }},
      {"pbvs_gain_inf", [](Params& p) -> double& { return p.pbvs_gain_inf; }},
      {"pbvs_gain_slope", [](Params& p) -> double& { return p.pbvs_gain_slope; }},
      {"cruise_height", [](Params& p) -> double& { return p.cruise_height; }},
      {"uwb_max_speed", [](Params& p) -> double& { return p.uwb_max_speed; }},
      {"uwb_slowdown_radius", [](Params& p) -> double& { return p.uwb_slowdown_radius; }},
      {"uwb_kp_z", [](Params& p) -> double& { return p.uwb_kp_z; }},
      {"hover_height", [](Params& p) -> double& { return p.hover_height; }},
      {"track_tolerance", [](Params& p) -> double& { return p.track_tolerance; }},
      {"track_height_tolerance", [](Params& p) -> double& { return p.track_height_tolerance; }},
      {"track_dwell_s", [](Params& p) -> double& { return p.track_dwell_s; }},
      {"descent_rate_min", [](Params& p) -> double& { return p.descent_rate_min; }},
      {"descent_rate_per_m", [](Params& p) -> double& { return p.descent_rate_per_m; }},
      {"descent_rate_max", [](Params& p) -> double& { return p.descent_rate_max; }},
      {"descent_tolerance_min", [](Params& p) -> double& { return p.descent_tolerance_min; }},
      {"descent_tolerance_per_m", [](Params& p) -> double& { return p.descent_tolerance_per_m; }},
      {"descent_exit_factor", [](Params& p) -> double& { return p.descent_exit_factor; }},
      {"descent_exit_s", [](Params& p) -> double& { return p.descent_exit_s; }},
      {"touch_height", [](Params& p) -> double& { return p.touch_height; }},
      {"touchdown_rate", [](Params& p) -> double& { return p.touchdown_rate; }},
      {"disarm_height", [](Params& p) -> double& { return p.disarm_height; }},
      {"disarm_max_error", [](Params& p) -> double& { return p.disarm_max_error; }},
      {"disarm_max_rel_speed", [](Params& p) -> double& { return p.disarm_max_rel_speed; }},
      {"touchdown_max_error", [](Params& p) -> double& { return p.touchdown_max_error; }},
      {"max_horizontal_speed", [](Params& p) -> double& { return p.max_horizontal_speed; }},
      {"max_up_speed", [](Params& p) -> double& { return p.max_up_speed; }},
      {"max_down_speed", [](Params& p) -> double& { return p.max_down_speed; }},
      {"max_accel", [](Params& p) -> double& { return p.max_accel; }},
      {"hold_climb_rate", [](Params& p) -> double& { return p.hold_climb_rate; }},
  };
  return table;
}

int& tunableInt(Params& p, const std::string& name) {
  if (name == "max_retries") return p.max_retries;
  throw std::logic_error("LandingFsm.cfg int parameter '" + name + "' has no Params member");
}

double& tunableDouble(Params& p, const std::string& name) {
  for (const auto& [key, member] : tunableDoubles()) {
    if (name == key) return member(p);
  }
  throw std::logic_error("LandingFsm.cfg parameter '" + name + "' has no Params member");
}

template <typename T>
void copyOne(T& member, T& field, bool to_config) {
  if (to_config) {
    field = member;
  } else {
    member = field;
  }
}

// Copies every cfg parameter between the config and the Params (to_config: into c). A cfg
// parameter without a member is a programming error, found by the first load.
void copyTunables(LandingFsmConfig* c, Params* p, bool to_config) {
  for (const auto& d : LandingFsmConfig::__getParamDescriptions__()) {
    if (const auto* dbl =
            dynamic_cast<const LandingFsmConfig::ParamDescription<double>*>(d.get())) {
      copyOne(tunableDouble(*p, d->name), c->*(dbl->field), to_config);
    } else if (const auto* in =
                   dynamic_cast<const LandingFsmConfig::ParamDescription<int>*>(d.get())) {
      copyOne(tunableInt(*p, d->name), c->*(in->field), to_config);
    } else {
      throw std::logic_error("LandingFsm.cfg parameter '" + d->name + "' of type " + d->type +
                             " has no Params member");
    }
  }
}

}  // namespace

void applyConfig(const LandingFsmConfig& c, Params* p) {
  LandingFsmConfig copy = c;
  copyTunables(&copy, p, false);
}

LandingFsmConfig toConfig(const Params& p) {
  LandingFsmConfig c = LandingFsmConfig::__getDefault__();
  Params copy = p;
  copyTunables(&c, &copy, true);
  return c;
}

}  // namespace landing_fsm
