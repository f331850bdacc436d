#include "pad_estimator/pad_estimator.h"

#include <algorithm>
#include <cmath>

namespace pad_estimator {

std::string EstimatorConfig::invalidReason() const {
  const std::string f = filter.invalidReason();
  if (!f.empty()) return f;
  if (!(visibility_timeout_s > 0.0)) return "visibility_timeout must be > 0";
  if (!(velocity_wait_s >= 0.0 && velocity_wait_s <= 1.0)) return "velocity_wait must be in [0, 1]";
  if (!(input_max_gap_s > 0.0)) return "input_max_gap must be > 0";
  if (!(prediction_timeout_s >= filter.reset_timeout_s && prediction_timeout_s <= 60.0)) {
    return "prediction_timeout must be in [reset_timeout, 60]";
  }
  return "";
}

PadEstimator::PadEstimator(const EstimatorConfig& config)
    : config_(config), filter_(config.filter) {}

void PadEstimator::addVehicleVelocity(double stamp, const Eigen::Vector3d& v) {
  filter_.addVehicleVelocity(stamp, v);
  velocity_seen_ = true;
  releaseHeld([this](const Held& h) { return velocityKnownAt(h.m.stamp); });
}

void PadEstimator::clearVehicleVelocity() {
  filter_.clearVehicleVelocity();
  held_.clear();
}

bool PadEstimator::velocityKnownAt(double t) const {
  return !velocity_seen_ || filter_.hasVehicleVelocityAt(t, config_.input_max_gap_s);
}

void PadEstimator::addTagPose(const PositionMeasurement& m, double now) {
  // Behind a held pose, a pose waits its turn: the filter fuses in capture order best
  // (an older pose after a newer one is replayed, which costs, but is right too).
  if (held_.empty() && velocityKnownAt(m.stamp)) return fuse(m);
  const auto pos = std::upper_bound(held_.begin(), held_.end(), m.stamp,
                                    [](double t, const Held& h) { return t < h.m.stamp; });
  held_.insert(pos, Held{m, now});
  releaseHeld([this](const Held& h) { return velocityKnownAt(h.m.stamp); });
}

template <typename Release>
void PadEstimator::releaseHeld(Release release) {
  while (!held_.empty() && release(held_.front())) {
    const PositionMeasurement m = held_.front().m;
    held_.pop_front();
    fuse(m);
  }
}

void PadEstimator::fuse(const PositionMeasurement& m) {
  MeasurementReport r;
  r.source = Source::kTag;
  r.stamp = m.stamp;
  r.result = filter_.addMeasurement(m, &r.innovation);
  r.gate = filter_.gate();
  reports_.push_back(r);
  using R = TargetFilter::Result;
  if (r.result == R::kFused || r.result == R::kStarted || r.result == R::kRestarted) {
    last_source_ = Source::kTag;
  }
}

std::vector<MeasurementReport> PadEstimator::takeReports() {
  std::vector<MeasurementReport> out;
  out.swap(reports_);
  return out;
}

PadEstimate PadEstimator::estimate(double now) {
  releaseHeld([&](const Held& h) {
    return velocityKnownAt(h.m.stamp) || now - h.arrived >= config_.velocity_wait_s;
  });
  if (filter_.initialised() && now - filter_.lastFusedStamp() > config_.prediction_timeout_s) {
    filter_.reset();
    expired_ = true;
    last_source_ = Source::kNone;
  }
  PadEstimate e;
  e.stamp = now;
  FilterState s;
  // Unconfirmed, the estimate may be one false detection: not a target yet.
  if (!filter_.confirmed() || !filter_.predict(now, &s)) return e;
  e.position_valid = true;
  e.source = last_source_;
  e.age = now - filter_.lastFusedStamp();
  e.visible = e.age <= config_.visibility_timeout_s;
  e.position = s.x.segment<3>(kPos);
  e.velocity = s.x.segment<3>(kVel);
  e.pad_velocity = filter_.padVelocity(s);
  e.acceleration_valid = filter_.estimatesAcceleration();
  if (e.acceleration_valid) e.acceleration = filter_.padAcceleration(s);
  e.heading_valid = s.heading_observed;  // only ever set when the filter estimates it
  if (e.heading_valid) {
    e.pad_yaw = std::remainder(s.x(kYaw), 2.0 * M_PI);
    e.pad_yaw_rate = s.x(kYawRate);
  }
  e.height_valid = true;
  e.height = -e.position.z();
  e.height_std = std::sqrt(std::max(s.P(kPos + 2, kPos + 2), 0.0));
  e.covariance = s.P.topLeftCorner<9, 9>();
  e.maneuver_probability = s.maneuver_probability;
  e.sway_probability = s.sway_probability;
  e.sway_period_s = s.sway_period_s;
  return e;
}

}  // namespace pad_estimator
