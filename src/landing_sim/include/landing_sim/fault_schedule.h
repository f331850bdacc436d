// Which of the scenario's faults are active at a given simulated time, and what
// they do. Each fault is active on [at_s, at_s + duration_s).
#pragma once

#include <vector>

#include "landing_sim/scenario.h"
#include "landing_sim/uwb_model.h"

namespace landing_sim {

class FaultSchedule {
 public:
  FaultSchedule(std::vector<Fault> faults, std::size_t anchor_count);

  bool cameraBlackout(double t) const { return active(FaultKind::kCameraBlackout, t); }
  bool framesFrozen(double t) const { return active(FaultKind::kFrozenFrames, t); }
  bool offboardRejected(double t) const { return active(FaultKind::kOffboardReject, t); }
  double extraLatency(double t) const;  // s, sum of the active latency spikes
  UwbFaultState uwb(double t) const;

 private:
  bool active(FaultKind kind, double t) const;
  std::vector<Fault> faults_;
  std::size_t anchor_count_;
};

}  // namespace landing_sim
