#include "pad_estimator/ros/pad_estimator_params.h"

#include <xmlrpcpp/XmlRpcValue.h>

#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace pad_estimator {
namespace {

// Whether a parameter server value has the type of T. roscpp's own conversions are too
// lenient for a flight configuration: getParam() rounds 1.5 to an int, and param()
// silently keeps the default for a value of the wrong type (`tag_size: "0.5 m"` must not
// fly 0.38 m).
bool hasTypeOf(const XmlRpc::XmlRpcValue& v, const int*) {
  return v.getType() == XmlRpc::XmlRpcValue::TypeInt;
}
bool hasTypeOf(const XmlRpc::XmlRpcValue& v, const double*) {
  return v.getType() == XmlRpc::XmlRpcValue::TypeInt ||
         v.getType() == XmlRpc::XmlRpcValue::TypeDouble;
}
bool hasTypeOf(const XmlRpc::XmlRpcValue& v, const bool*) {
  return v.getType() == XmlRpc::XmlRpcValue::TypeBoolean;
}
bool hasTypeOf(const XmlRpc::XmlRpcValue& v, const std::string*) {
  return v.getType() == XmlRpc::XmlRpcValue::TypeString;
}

// Reads ~name into *value when it is set (else *value keeps the documented default).
// Throws naming the key for a value of the wrong type, or one failing `ok`.
template <typename T>
void read(const ros::NodeHandle& pnh, const std::string& name, T* value,
          const std::function<bool(const T&)>& ok, const char* requirement) {
  XmlRpc::XmlRpcValue raw;
  if (pnh.getParam(name, raw)) {
    if (!hasTypeOf(raw, value) || !pnh.getParam(name, *value)) {
      throw std::invalid_argument("~" + name + " has the wrong type (" + requirement + ")");
    }
  }
  if (!ok(*value)) {
    std::ostringstream s;
    s << "~" << name << " = " << *value << " " << requirement;
    throw std::invalid_argument(s.str());
  }
}

const std::function<bool(const double&)> kPositive = [](const double& v) {
  return v > 0.0 && std::isfinite(v);
};
const std::function<bool(const bool&)> kAnyBool = [](const bool&) { return true; };
const std::function<bool(const double&)> kNonNegative = [](const double& v) {
  return v >= 0.0 && std::isfinite(v);
};
const std::function<bool(const std::string&)> kFrameName = [](const std::string& s) {
  return !s.empty();
};

std::function<bool(const double&)> inRange(double lo, double hi) {
  return [lo, hi](const double& v) { return v >= lo && v <= hi; };  // false for NaN
}

}  // namespace

// The parameter reader is tag_servo's (and landing_fsm's, uwb_localizer's) again: issue
// 13 makes it one.
EstimatorConfig loadEstimatorParams(const ros::NodeHandle& pnh, EstimatorNodeParams* node) {
  EstimatorConfig p;
  FilterConfig& fc = p.filter;
  read(pnh, "accel_noise", &fc.accel_noise, kPositive, "must be > 0 (m/s^2/sqrt(Hz))");
  read(pnh, "pad_accel_std", &fc.pad_accel_std, kNonNegative, "must be >= 0 (m/s^2)");
  read(pnh, "pad_accel_tau", &fc.pad_accel_tau_s, kPositive, "must be > 0 (s)");
  read(pnh, "pad_yaw_rate_std", &fc.pad_yaw_rate_std, inRange(0.0, 10.0),
       "must be in [0, 10] (rad/s)");
  read(pnh, "pad_yaw_rate_tau", &fc.pad_yaw_rate_tau_s, kPositive, "must be > 0 (s)");
  // The steady model is the manoeuvring one without its acceleration: both alike otherwise.
  const double pad_accel_std = fc.pad_accel_std;
  read<double>(
      pnh, "maneuver_switch", &fc.maneuver_switch_s,
      [pad_accel_std](const double& v) {
        return v == 0.0 || (v > 0.0 && v <= 1e6 && pad_accel_std > 0.0);
      },
      "must be 0, or in (0, 1e6] with ~pad_accel_std > 0 (s)");
  const double accel_noise = fc.accel_noise;
  const bool mixes = fc.maneuver_switch_s > 0.0;
  read<double>(
      pnh, "steady_accel_noise", &fc.steady_accel_noise,
      [accel_noise, mixes](const double& v) { return v > 0.0 && (!mixes || v <= accel_noise); },
      "must be > 0, and <= ~accel_noise with ~maneuver_switch > 0 (m/s^2/sqrt(Hz))");
  read<int>(
      pnh, "sway_models", &fc.sway_models,
      [mixes](const int& v) { return v == 0 || (v > 0 && v <= 16 && mixes); },
      "must be 0, or in [1, 16] with ~maneuver_switch > 0");
  read(pnh, "sway_period_min", &fc.sway_period_min_s, inRange(0.1, 1000.0),
       "must be in [0.1, 1000] (s)");
  const double period_min = fc.sway_period_min_s;
  read<double>(
      pnh, "sway_period_max", &fc.sway_period_max_s,
      [period_min](const double& v) { return v >= period_min && v <= 1000.0; },
      "must be in [~sway_period_min, 1000] (s)");
  read(pnh, "sway_accel_std", &fc.sway_accel_std, inRange(1e-3, 100.0),
       "must be in [0.001, 100] (m/s^2)");
  read<double>(
      pnh, "sway_damping", &fc.sway_damping, [](const double& v) { return v > 0.0 && v < 1.0; },
      "must be in (0, 1)");
  read(pnh, "initial_velocity_std", &fc.initial_velocity_std, kPositive, "must be > 0 (m/s)");
  read(pnh, "vehicle_velocity_std", &fc.vehicle_velocity_std, inRange(0.0, 10.0),
       "must be in [0, 10] (m/s)");
  read(pnh, "gate_chi2", &fc.gate_chi2, kPositive, "must be > 0");
  read<int>(
      pnh, "max_rejections", &fc.max_rejections, [](const int& v) { return v >= 1; },
      "must be >= 1");
  read(pnh, "history", &fc.history_s, kPositive, "must be > 0 (s)");
  const double history = fc.history_s;
  read(pnh, "reset_timeout", &fc.reset_timeout_s, kPositive, "must be > 0 (s)");
  read<double>(
      pnh, "confirm_window", &fc.confirm_window_s,
      [history](const double& v) { return v >= 0.0 && v <= history; },
      "must be in [0, ~history] (s)");

  read(pnh, "visibility_timeout", &p.visibility_timeout_s, kPositive, "must be > 0 (s)");
  read(pnh, "velocity_wait", &p.velocity_wait_s, inRange(0.0, 1.0), "must be in [0, 1] (s)");
  read(pnh, "input_max_gap", &p.input_max_gap_s, kPositive, "must be > 0 (s)");
  const double reset_timeout = fc.reset_timeout_s;
  read<double>(
      pnh, "prediction_timeout", &p.prediction_timeout_s,
      [reset_timeout](const double& v) { return v >= reset_timeout && v <= 60.0; },
      "must be in [~reset_timeout, 60] (s)");
  read(pnh, "uwb_bias_std", &fc.uwb_bias_std, inRange(0.0, 100.0), "must be in [0, 100] (m)");
  read(pnh, "uwb_bias_tau", &fc.uwb_bias_tau_s, kPositive, "must be > 0 (s)");
  read(pnh, "uwb_gate_chi2", &fc.uwb_gate_chi2, kPositive, "must be > 0");
  read(pnh, "uwb_tag_holdoff", &fc.uwb_tag_holdoff_s, inRange(0.0, 60.0), "must be in [0, 60] (s)");
  read(pnh, "height_gate_chi2", &fc.height_gate_chi2, kPositive, "must be > 0");
  read(pnh, "uwb_pair_max_gap", &p.uwb_pair_max_gap_s, inRange(1e-3, 2.0),
       "must be in [0.001, 2] (s)");
  read(pnh, "rangefinder_std", &p.rangefinder_std, inRange(1e-4, 10.0),
       "must be in [0.0001, 10] (m)");
  read(pnh, "height_timeout", &p.height_timeout_s, kPositive, "must be > 0 (s)");
  XmlRpc::XmlRpcValue pad;
  if (pnh.getParam("pad_static_position", pad)) {
    // [x, y, z] in the uwb frame (m); unset or empty = the pad carries a UWB tag.
    if (pad.getType() != XmlRpc::XmlRpcValue::TypeArray || (pad.size() != 0 && pad.size() != 3)) {
      throw std::invalid_argument("~pad_static_position must be [x, y, z] (m, uwb frame) or []");
    }
    for (int i = 0; i < pad.size(); ++i) {
      const auto type = pad[i].getType();
      if (type != XmlRpc::XmlRpcValue::TypeDouble && type != XmlRpc::XmlRpcValue::TypeInt) {
        throw std::invalid_argument("~pad_static_position must be [x, y, z] (m, uwb frame)");
      }
      p.pad_static_position(i) = type == XmlRpc::XmlRpcValue::TypeInt
                                     ? static_cast<double>(static_cast<int>(pad[i]))
                                     : static_cast<double>(pad[i]);
    }
    p.pad_static = pad.size() == 3;
    if (p.pad_static && !p.pad_static_position.allFinite()) {
      throw std::invalid_argument("~pad_static_position must be finite");
    }
  }
  if (node) {
    read(pnh, "uwb_frame", &node->uwb_frame, kFrameName, "must not be empty");
    read(pnh, "use_rangefinder", &node->use_rangefinder, kAnyBool, "bool");
    read(pnh, "target_rate", &node->target_rate_hz, inRange(30.0, 1000.0),
         "must be in [30, 1000] (Hz)");
    read(pnh, "level_axes_frame", &node->level_axes_frame, kFrameName, "must not be empty");
    read<double>(
        pnh, "max_future_stamp", &node->max_future_stamp_s,
        [history](const double& v) { return v > 0.0 && v < history; },
        "must be in (0, ~history) (s)");
  }
  const std::string invalid = p.invalidReason();  // what the checks above may have missed
  if (!invalid.empty()) throw std::invalid_argument("~" + invalid);
  return p;
}

}  // namespace pad_estimator
