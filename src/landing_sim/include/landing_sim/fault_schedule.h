// Which of the scenario's faults are active at a given simulated time, and what
// they do. Each fault is active on [start, start + duration_s): start = at_s, or for a
// height-triggered fault the first step at or after at_s with the vehicle at most
// at_height above the pad top (update() finds it; queries for earlier times are then
// answered consistently, e.g. for the capture time of a delayed frame).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "landing_sim/scenario.h"
#include "landing_sim/uwb_model.h"

namespace landing_sim {

class FaultSchedule {
 public:
  FaultSchedule(std::vector<Fault> faults, std::size_t anchor_count);

  // Once per physics step: starts the height-triggered faults whose condition holds.
  void update(double t, double height_above_pad);
  // The faults that started since the last call (for the one-shot kinds), in order.
  std::vector<Fault> takeStarted();

  bool cameraBlackout(double t) const { return active(FaultKind::kCameraBlackout, t); }
  bool framesFrozen(double t) const { return active(FaultKind::kFrozenFrames, t); }
  bool offboardRejected(double t) const { return active(FaultKind::kOffboardReject, t); }
  bool armingRejected(double t) const { return active(FaultKind::kArmingReject, t); }
  bool padUwbDown(double t) const { return active(FaultKind::kPadUwbDropout, t); }
  double extraLatency(double t) const;               // s, sum of the active latency spikes
  std::string cameraInfoCorruption(double t) const;  // mode of an active fault, "" = none
  std::string imageCorruption(double t) const;       // mode of an active fault, "" = none
  Eigen::Vector2d windGust(double t) const;          // m/s, sum of the active gusts
  // Sums of the active pad maneuvers: acceleration along the heading (m/s^2) and yaw
  // rate (rad/s).
  void padManeuver(double t, double* accel, double* yaw_rate) const;
  UwbFaultState uwb(double t) const;

 private:
  bool active(FaultKind kind, double t) const;
  bool activeAt(std::size_t i, double t) const;
  const std::string& activeMode(FaultKind kind, double t) const;
  std::vector<Fault> faults_;
  std::vector<double> start_;   // s; +inf until a height-triggered fault starts
  std::vector<bool> reported_;  // returned by takeStarted()
  double last_update_ = -1.0;
  std::size_t anchor_count_;
};

}  // namespace landing_sim
