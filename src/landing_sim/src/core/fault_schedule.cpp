#include "landing_sim/fault_schedule.h"

#include <cmath>
#include <limits>

namespace landing_sim {

FaultSchedule::FaultSchedule(std::vector<Fault> faults, std::size_t anchor_count)
    : faults_(std::move(faults)), anchor_count_(anchor_count) {
  for (const Fault& f : faults_) {
    start_.push_back(f.heightTriggered() ? std::numeric_limits<double>::infinity() : f.at_s);
  }
  reported_.assign(faults_.size(), false);
}

void FaultSchedule::update(double t, double height_above_pad) {
  last_update_ = t;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const Fault& f = faults_[i];
    if (f.heightTriggered() && std::isinf(start_[i]) && t >= f.at_s &&
        height_above_pad <= f.at_height) {
      start_[i] = t;
    }
  }
}

std::vector<Fault> FaultSchedule::takeStarted() {
  std::vector<Fault> out;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (!reported_[i] && start_[i] <= last_update_) {
      reported_[i] = true;
      out.push_back(faults_[i]);
    }
  }
  return out;
}

bool FaultSchedule::activeAt(std::size_t i, double t) const {
  return t >= start_[i] && t < start_[i] + faults_[i].duration_s;
}

bool FaultSchedule::active(FaultKind kind, double t) const {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (faults_[i].kind == kind && activeAt(i, t)) return true;
  }
  return false;
}

const std::string& FaultSchedule::activeMode(FaultKind kind, double t) const {
  static const std::string none;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (faults_[i].kind == kind && activeAt(i, t)) return faults_[i].mode;
  }
  return none;
}

std::string FaultSchedule::cameraInfoCorruption(double t) const {
  return activeMode(FaultKind::kCameraInfoCorrupt, t);
}

std::string FaultSchedule::imageCorruption(double t) const {
  return activeMode(FaultKind::kImageCorrupt, t);
}

double FaultSchedule::extraLatency(double t) const {
  double extra = 0.0;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (faults_[i].kind == FaultKind::kLatencySpike && activeAt(i, t)) {
      extra += faults_[i].extra_latency_s;
    }
  }
  return extra;
}

Eigen::Vector2d FaultSchedule::windGust(double t) const {
  Eigen::Vector2d v = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (faults_[i].kind == FaultKind::kWindGust && activeAt(i, t)) v += faults_[i].velocity;
  }
  return v;
}

void FaultSchedule::padManeuver(double t, double* accel, double* yaw_rate) const {
  *accel = 0.0;
  *yaw_rate = 0.0;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (faults_[i].kind == FaultKind::kPadManeuver && activeAt(i, t)) {
      *accel += faults_[i].accel;
      *yaw_rate += faults_[i].yaw_rate_deg * M_PI / 180.0;
    }
  }
}

UwbFaultState FaultSchedule::uwb(double t) const {
  UwbFaultState s;
  s.anchor_down.assign(anchor_count_, false);
  s.extra_bias.assign(anchor_count_, 0.0);
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const Fault& f = faults_[i];
    if (!activeAt(i, t)) continue;
    for (int a : f.anchors) {
      if (a < 0 || static_cast<std::size_t>(a) >= anchor_count_) continue;
      if (f.kind == FaultKind::kUwbAnchorDropout) s.anchor_down[a] = true;
      if (f.kind == FaultKind::kNlosBurst) s.extra_bias[a] += f.bias;
    }
  }
  return s;
}

}  // namespace landing_sim
