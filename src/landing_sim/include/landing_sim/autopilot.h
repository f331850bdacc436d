// Emulation of the PX4 logic the landing stack talks to through mavros: arming,
// flight modes, the OFFBOARD handshake and its failsafe, position hold.
//
// Rules (PX4 behaviour, simplified):
// - OFFBOARD is accepted only once velocity setpoints have been streaming without a
//   gap longer than setpoint_timeout_s for at least offboard_stream_s;
// - in OFFBOARD, if no setpoint arrives for setpoint_timeout_s the autopilot leaves
//   for AUTO.LOITER and holds the position it has at that moment;
// - POSCTL and AUTO.LOITER hold a position (P control on the local estimate);
//   AUTO.LAND descends at land_speed and disarms at touchdown;
// - disarming is always accepted (in the air the vehicle then falls); arming is
//   refused in the air.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "landing_sim/scenario.h"
#include "landing_sim/vehicle.h"

namespace landing_sim {

struct AutopilotEvent {
  double time = 0.0;
  std::string text;  // e.g. "mode POSCTL -> OFFBOARD (requested)"
};

class Autopilot {
 public:
  Autopilot(const AutopilotConfig& config, double max_speed, const Eigen::Vector3d& position);

  void onSetpoint(double t, const Eigen::Vector3d& velocity, double yaw_rate);
  // Returns whether the mode is known (mavros' mode_sent); whether it was accepted
  // shows in mode(). *why explains a refusal.
  bool requestMode(double t, const std::string& mode, bool offboard_rejected,
                   const Eigen::Vector3d& position, std::string* why);
  // Returns whether the command was accepted.
  bool requestArming(double t, bool arm, bool in_air, std::string* why);
  // Failsafes; position = current local estimate.
  void update(double t, const Eigen::Vector3d& position);
  // Touchdown seen by the land detector (auto-disarm in AUTO.LAND).
  void onTouchdown(double t);
  // The pilot switches to `mode` on the remote (fault pilot_takeover). OFFBOARD requests
  // after it are still served, as PX4 does, but counted: a stack that asks for OFFBOARD
  // again fights the pilot.
  void pilotTakeover(double t, const std::string& mode, const Eigen::Vector3d& position);
  int offboardRequestsAfterTakeover() const { return offboard_after_takeover_; }
  // How often OFFBOARD was left because the setpoint stream stopped for longer than
  // setpoint_timeout_s (PX4's COM_OF_LOSS_T failsafe).
  int setpointTimeouts() const { return setpoint_timeouts_; }

  VehicleCommand command(const Eigen::Vector3d& position) const;

  bool armed() const { return armed_; }
  const std::string& mode() const { return mode_; }
  bool streaming(double t) const;
  // Events since the last call, for logging.
  std::vector<AutopilotEvent> takeEvents();

  static bool knownMode(const std::string& mode);

 private:
  void setMode(double t, const std::string& mode, const std::string& why,
               const Eigen::Vector3d& position);
  AutopilotConfig config_;
  double max_speed_;
  bool armed_ = true;
  std::string mode_;
  Eigen::Vector3d hold_position_;
  bool have_setpoint_ = false;
  double stream_start_ = 0.0;
  double last_setpoint_time_ = 0.0;
  Eigen::Vector3d setpoint_velocity_ = Eigen::Vector3d::Zero();
  double setpoint_yaw_rate_ = 0.0;
  std::vector<AutopilotEvent> events_;
  bool pilot_took_over_ = false;
  int offboard_after_takeover_ = 0;
  int setpoint_timeouts_ = 0;
};

}  // namespace landing_sim
