#include "landing_sim/autopilot.h"

#include <algorithm>
#include <sstream>

namespace landing_sim {

Autopilot::Autopilot(const AutopilotConfig& config, double max_speed,
                     const Eigen::Vector3d& position)
    : config_(config), max_speed_(max_speed), mode_(config.start_mode), hold_position_(position) {}

bool Autopilot::knownMode(const std::string& mode) {
  return mode == "POSCTL" || mode == "AUTO.LOITER" || mode == "OFFBOARD" || mode == "AUTO.LAND";
}

bool Autopilot::streaming(double t) const {
  return have_setpoint_ && t - last_setpoint_time_ <= config_.setpoint_timeout_s;
}

void Autopilot::onSetpoint(double t, const Eigen::Vector3d& velocity, double yaw_rate) {
  if (!streaming(t)) stream_start_ = t;
  have_setpoint_ = true;
  last_setpoint_time_ = t;
  setpoint_velocity_ = velocity;
  setpoint_yaw_rate_ = yaw_rate;
}

void Autopilot::setMode(double t, const std::string& mode, const std::string& why,
                        const Eigen::Vector3d& position) {
  if (mode == mode_) return;
  events_.push_back({t, "mode " + mode_ + " -> " + mode + " (" + why + ")"});
  mode_ = mode;
  hold_position_ = position;
}

bool Autopilot::requestMode(double t, const std::string& mode, bool offboard_rejected,
                            const Eigen::Vector3d& position, std::string* why) {
  if (!knownMode(mode)) {
    *why = "unknown mode '" + mode + "'";
    return false;
  }
  why->clear();
  if (mode == "OFFBOARD" && pilot_took_over_) ++offboard_after_takeover_;
  if (mode == "OFFBOARD") {
    if (offboard_rejected) {
      *why = "OFFBOARD rejected (fault offboard_reject)";
    } else if (!streaming(t) || t - stream_start_ < config_.offboard_stream_s) {
      std::ostringstream s;
      s << "OFFBOARD rejected: setpoints streamed for " << (streaming(t) ? t - stream_start_ : 0.0)
        << " s, need " << config_.offboard_stream_s << " s";
      *why = s.str();
    }
  }
  if (!why->empty()) {
    events_.push_back({t, *why});
    return true;  // mavros sent it; the autopilot refused
  }
  setMode(t, mode, "requested", position);
  return true;
}

bool Autopilot::requestArming(double t, bool arm, bool in_air, std::string* why) {
  why->clear();
  if (arm == armed_) return true;
  if (arm && in_air) {
    *why = "arming refused: vehicle not landed";
    events_.push_back({t, *why});
    return false;
  }
  armed_ = arm;
  events_.push_back({t, arm ? "armed" : (in_air ? "disarmed in the air" : "disarmed")});
  return true;
}

void Autopilot::update(double t, const Eigen::Vector3d& position) {
  if (mode_ == "OFFBOARD" && !streaming(t)) {
    if (armed_) ++setpoint_timeouts_;  // a disarmed vehicle leaving OFFBOARD is harmless
    setMode(t, "AUTO.LOITER",
            "setpoints lost for more than " + std::to_string(config_.setpoint_timeout_s) + " s",
            position);
  }
}

void Autopilot::pilotTakeover(double t, const std::string& mode, const Eigen::Vector3d& position) {
  pilot_took_over_ = true;
  setMode(t, mode, "pilot took over", position);
}

void Autopilot::onTouchdown(double t) {
  if (mode_ == "AUTO.LAND" && armed_) {
    armed_ = false;
    events_.push_back({t, "disarmed (AUTO.LAND touchdown)"});
  }
}

VehicleCommand Autopilot::command(const Eigen::Vector3d& position) const {
  VehicleCommand c;
  c.motors_on = armed_;
  if (mode_ == "OFFBOARD") {
    c.velocity = setpoint_velocity_;
    c.yaw_rate = setpoint_yaw_rate_;
    return c;
  }
  Eigen::Vector3d v = config_.hold_gain * (hold_position_ - position);
  if (mode_ == "AUTO.LAND") v.z() = -config_.land_speed;
  const double h = v.head<2>().norm();
  if (h > max_speed_) v.head<2>() *= max_speed_ / h;
  v.z() = std::clamp(v.z(), -max_speed_, max_speed_);
  c.velocity = v;
  return c;
}

std::vector<AutopilotEvent> Autopilot::takeEvents() {
  std::vector<AutopilotEvent> out;
  out.swap(events_);
  return out;
}

}  // namespace landing_sim
