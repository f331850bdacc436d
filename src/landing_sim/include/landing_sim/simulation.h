// The whole simulated world of one landing trial, ROS-free: vehicle, autopilot
// emulation and its state estimate, moving pad, wind, UWB, rangefinder, faults and
// the landing judge, advanced in fixed physics steps. Sensor epochs fall on the
// physics grid (time = step index / physics rate) and are handed out as events;
// the camera's rendering lives in CameraSensor.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "landing_sim/autopilot.h"
#include "landing_sim/fault_schedule.h"
#include "landing_sim/landing_judge.h"
#include "landing_sim/local_position_estimator.h"
#include "landing_sim/platform_motion.h"
#include "landing_sim/rangefinder.h"
#include "landing_sim/scenario.h"
#include "landing_sim/uwb_model.h"
#include "landing_sim/vehicle.h"
#include "landing_sim/wind_model.h"

namespace landing_sim {

struct UwbEpoch {
  double time = 0.0;
  std::vector<UwbRangeSample> vehicle_tag;  // tag at the vehicle centre
  std::vector<UwbRangeSample> pad_tag;      // tag at the pad centre
};

struct CameraCapture {
  double time = 0.0;
  Eigen::Isometry3d world_from_base = Eigen::Isometry3d::Identity();  // true pose, tilt included
  PadState pad;
};

struct RangefinderReading {
  double time = 0.0;
  std::optional<double> range;  // m; empty = out of range
};

class Simulation {
 public:
  static constexpr double kRangefinderRateHz = 20.0;

  // Throws std::invalid_argument for a physics rate that is not positive or slower
  // than a sensor rate.
  Simulation(const Scenario& scenario, double physics_rate_hz);

  void step();
  double time() const { return static_cast<double>(step_) / rate_hz_; }
  double dt() const { return 1.0 / rate_hz_; }

  // mavros inputs, taking effect at the current time.
  void onSetpoint(const Eigen::Vector3d& velocity_enu, double yaw_rate);
  bool requestMode(const std::string& mode, std::string* why);
  bool requestArming(bool arm, std::string* why);

  // Sensor epochs that fell due during the last step().
  std::optional<UwbEpoch> takeUwbEpoch();
  std::optional<CameraCapture> takeCameraCapture();
  std::optional<RangefinderReading> takeRangefinder();
  std::vector<AutopilotEvent> takeAutopilotEvents() { return autopilot_.takeEvents(); }
  // operator_abort / operator_start faults that started during the last step(): the ROS
  // layer calls the stack's services for them.
  std::vector<FaultKind> takeOperatorCommands();

  const Scenario& scenario() const { return scenario_; }
  const VehicleState& vehicle() const { return vehicle_.state(); }
  const PadState& pad() const { return pad_; }
  const Autopilot& autopilot() const { return autopilot_; }
  const LocalPositionEstimator& estimator() const { return estimator_; }
  const FaultSchedule& faults() const { return faults_; }
  const LandingJudge& judge() const { return judge_; }
  Eigen::Vector3d wind() const { return wind_now_; }  // m/s, gusts and wind_gust faults
  bool landed() const { return judge_.inContact(); }  // for mavros/extended_state
  bool finished() const { return judge_.finished(); }
  const LandingOutcome& outcome() const { return judge_.outcome(); }

 private:
  bool due(std::int64_t* next_index, double rate_hz);
  void applyStartedFaults(double t);
  void stepPadManeuver(double t, double dt);
  Scenario scenario_;
  double rate_hz_;
  std::int64_t step_ = 0;
  FaultSchedule faults_;
  PlatformMotion platform_;
  PadState pad_;
  WindModel wind_;
  Vehicle vehicle_;
  LocalPositionEstimator estimator_;
  Autopilot autopilot_;
  Rangefinder rangefinder_;
  UwbModel uwb_vehicle_;
  UwbModel uwb_pad_;
  LandingJudge judge_;
  std::int64_t next_uwb_ = 1, next_camera_ = 1, next_rangefinder_ = 1;  // epoch k at k / rate
  std::optional<UwbEpoch> uwb_epoch_;
  std::optional<CameraCapture> camera_capture_;
  std::optional<RangefinderReading> rangefinder_reading_;
  std::vector<FaultKind> operator_commands_;
  Eigen::Vector3d wind_now_ = Eigen::Vector3d::Zero();
  // pad_maneuver: what the maneuvers added to the scripted platform motion.
  Eigen::Vector3d maneuver_offset_ = Eigen::Vector3d::Zero();    // m, world
  Eigen::Vector3d maneuver_velocity_ = Eigen::Vector3d::Zero();  // m/s, world
  double maneuver_yaw_ = 0.0, maneuver_yaw_rate_ = 0.0;          // rad, rad/s
};

}  // namespace landing_sim
