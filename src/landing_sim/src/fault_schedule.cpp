#include "landing_sim/fault_schedule.h"

namespace landing_sim {

FaultSchedule::FaultSchedule(std::vector<Fault> faults, std::size_t anchor_count)
    : faults_(std::move(faults)), anchor_count_(anchor_count) {}

bool FaultSchedule::active(FaultKind kind, double t) const {
  for (const Fault& f : faults_) {
    if (f.kind == kind && f.activeAt(t)) return true;
  }
  return false;
}

double FaultSchedule::extraLatency(double t) const {
  double extra = 0.0;
  for (const Fault& f : faults_) {
    if (f.kind == FaultKind::kLatencySpike && f.activeAt(t)) extra += f.extra_latency_s;
  }
  return extra;
}

UwbFaultState FaultSchedule::uwb(double t) const {
  UwbFaultState s;
  s.anchor_down.assign(anchor_count_, false);
  s.extra_bias.assign(anchor_count_, 0.0);
  for (const Fault& f : faults_) {
    if (!f.activeAt(t)) continue;
    for (int a : f.anchors) {
      if (a < 0 || static_cast<std::size_t>(a) >= anchor_count_) continue;
      if (f.kind == FaultKind::kUwbAnchorDropout) s.anchor_down[a] = true;
      if (f.kind == FaultKind::kNlosBurst) s.extra_bias[a] += f.bias;
    }
  }
  return s;
}

}  // namespace landing_sim
