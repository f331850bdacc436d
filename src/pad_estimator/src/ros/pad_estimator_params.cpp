#include "pad_estimator/ros/pad_estimator_params.h"

#include <xmlrpcpp/XmlRpcValue.h>

#include <cmath>
#include <stdexcept>

#include "landing_common/ros/param.h"

namespace pad_estimator {

namespace param = landing_common::param;

EstimatorConfig loadEstimatorParams(const ros::NodeHandle& pnh, EstimatorNodeParams* node) {
  EstimatorConfig p;
  FilterConfig& fc = p.filter;
  param::read(pnh, "accel_noise", &fc.accel_noise, param::positive(),
              "must be > 0 (m/s^2/sqrt(Hz))");
  param::read(pnh, "pad_accel_std", &fc.pad_accel_std, param::nonNegative(),
              "must be >= 0 (m/s^2)");
  param::read(pnh, "pad_accel_tau", &fc.pad_accel_tau_s, param::positive(), "must be > 0 (s)");
  param::read(pnh, "pad_yaw_rate_std", &fc.pad_yaw_rate_std, param::inRange(0.0, 10.0),
              "must be in [0, 10] (rad/s)");
  param::read(pnh, "pad_yaw_rate_tau", &fc.pad_yaw_rate_tau_s, param::positive(),
              "must be > 0 (s)");
  // The steady model is the manoeuvring one without its acceleration: both alike otherwise.
  const double pad_accel_std = fc.pad_accel_std;
  param::read<double>(
      pnh, "maneuver_switch", &fc.maneuver_switch_s,
      [pad_accel_std](const double& v) {
        return v == 0.0 || (v > 0.0 && v <= 1e6 && pad_accel_std > 0.0);
      },
      "must be 0, or in (0, 1e6] with ~pad_accel_std > 0 (s)");
  const double accel_noise = fc.accel_noise;
  const bool mixes = fc.maneuver_switch_s > 0.0;
  param::read<double>(
      pnh, "steady_accel_noise", &fc.steady_accel_noise,
      [accel_noise, mixes](const double& v) { return v > 0.0 && (!mixes || v <= accel_noise); },
      "must be > 0, and <= ~accel_noise with ~maneuver_switch > 0 (m/s^2/sqrt(Hz))");
  param::read<int>(
      pnh, "sway_models", &fc.sway_models,
      [mixes](const int& v) { return v == 0 || (v > 0 && v <= 16 && mixes); },
      "must be 0, or in [1, 16] with ~maneuver_switch > 0");
  param::read(pnh, "sway_period_min", &fc.sway_period_min_s, param::inRange(0.1, 1000.0),
              "must be in [0.1, 1000] (s)");
  const double period_min = fc.sway_period_min_s;
  param::read<double>(
      pnh, "sway_period_max", &fc.sway_period_max_s,
      [period_min](const double& v) { return v >= period_min && v <= 1000.0; },
      "must be in [~sway_period_min, 1000] (s)");
  param::read(pnh, "sway_accel_std", &fc.sway_accel_std, param::inRange(1e-3, 100.0),
              "must be in [0.001, 100] (m/s^2)");
  param::read<double>(
      pnh, "sway_damping", &fc.sway_damping, [](const double& v) { return v > 0.0 && v < 1.0; },
      "must be in (0, 1)");
  param::read(pnh, "initial_velocity_std", &fc.initial_velocity_std, param::positive(),
              "must be > 0 (m/s)");
  param::read(pnh, "vehicle_velocity_std", &fc.vehicle_velocity_std, param::inRange(0.0, 10.0),
              "must be in [0, 10] (m/s)");
  param::read(pnh, "gate_chi2", &fc.gate_chi2, param::positive(), "must be > 0");
  param::read<int>(
      pnh, "max_rejections", &fc.max_rejections, [](const int& v) { return v >= 1; },
      "must be >= 1");
  param::read(pnh, "history", &fc.history_s, param::positive(), "must be > 0 (s)");
  const double history = fc.history_s;
  param::read(pnh, "reset_timeout", &fc.reset_timeout_s, param::positive(), "must be > 0 (s)");
  param::read<double>(
      pnh, "confirm_window", &fc.confirm_window_s,
      [history](const double& v) { return v >= 0.0 && v <= history; },
      "must be in [0, ~history] (s)");

  param::read(pnh, "visibility_timeout", &p.visibility_timeout_s, param::positive(),
              "must be > 0 (s)");
  param::read(pnh, "velocity_wait", &p.velocity_wait_s, param::inRange(0.0, 1.0),
              "must be in [0, 1] (s)");
  param::read(pnh, "input_max_gap", &p.input_max_gap_s, param::positive(), "must be > 0 (s)");
  const double reset_timeout = fc.reset_timeout_s;
  param::read<double>(
      pnh, "prediction_timeout", &p.prediction_timeout_s,
      [reset_timeout](const double& v) { return v >= reset_timeout && v <= 60.0; },
      "must be in [~reset_timeout, 60] (s)");
  param::read(pnh, "uwb_bias_std", &fc.uwb_bias_std, param::inRange(0.0, 100.0),
              "must be in [0, 100] (m)");
  param::read(pnh, "uwb_bias_tau", &fc.uwb_bias_tau_s, param::positive(), "must be > 0 (s)");
  param::read(pnh, "uwb_gate_chi2", &fc.uwb_gate_chi2, param::positive(), "must be > 0");
  param::read(pnh, "uwb_tag_holdoff", &fc.uwb_tag_holdoff_s, param::inRange(0.0, 60.0),
              "must be in [0, 60] (s)");
  param::read(pnh, "height_gate_chi2", &fc.height_gate_chi2, param::positive(), "must be > 0");
  param::read(pnh, "uwb_pair_max_gap", &p.uwb_pair_max_gap_s, param::inRange(1e-3, 2.0),
              "must be in [0.001, 2] (s)");
  param::read(pnh, "rangefinder_std", &p.rangefinder_std, param::inRange(1e-4, 10.0),
              "must be in [0.0001, 10] (m)");
  param::read(pnh, "height_timeout", &p.height_timeout_s, param::positive(), "must be > 0 (s)");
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
    param::read(pnh, "uwb_frame", &node->uwb_frame, param::nonEmpty(), "must not be empty");
    param::read(pnh, "use_rangefinder", &node->use_rangefinder, param::any<bool>(), "bool");
    param::read(pnh, "target_rate", &node->target_rate_hz, param::inRange(30.0, 1000.0),
                "must be in [30, 1000] (Hz)");
    param::read(pnh, "level_axes_frame", &node->level_axes_frame, param::nonEmpty(),
                "must not be empty");
    param::read<double>(
        pnh, "max_future_stamp", &node->max_future_stamp_s,
        [history](const double& v) { return v > 0.0 && v < history; },
        "must be in (0, ~history) (s)");
  }
  const std::string invalid = p.invalidReason();  // what the checks above may have missed
  if (!invalid.empty()) throw std::invalid_argument("~" + invalid);
  return p;
}

}  // namespace pad_estimator
