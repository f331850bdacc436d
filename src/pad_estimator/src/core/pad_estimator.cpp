#include "pad_estimator/pad_estimator.h"

#include <algorithm>
#include <cmath>

namespace pad_estimator {

namespace {
// A beam more than 60 deg from the vertical (cos 0.5) reads no height worth fusing.
constexpr double kMinCosTilt = 0.5;
}  // namespace

Source sourceOf(PositionMeasurement::Kind kind) {
  switch (kind) {
    case PositionMeasurement::kTag:
      return Source::kTag;
    case PositionMeasurement::kUwb:
      return Source::kUwb;
    case PositionMeasurement::kHeight:
      return Source::kRangefinder;
  }
  return Source::kNone;
}

std::string EstimatorConfig::invalidReason() const {
  const std::string f = filter.invalidReason();
  if (!f.empty()) return f;
  if (!(visibility_timeout_s > 0.0)) return "visibility_timeout must be > 0";
  if (!(velocity_wait_s >= 0.0 && velocity_wait_s <= 1.0)) return "velocity_wait must be in [0, 1]";
  if (!(input_max_gap_s > 0.0)) return "input_max_gap must be > 0";
  if (!(prediction_timeout_s >= filter.reset_timeout_s && prediction_timeout_s <= 60.0)) {
    return "prediction_timeout must be in [reset_timeout, 60]";
  }
  if (!(uwb_pair_max_gap_s > 0.0 && uwb_pair_max_gap_s <= 2.0)) {
    return "uwb_pair_max_gap must be in (0, 2]";
  }
  if (pad_static && !pad_static_position.allFinite()) return "pad_static_position must be finite";
  if (!(rangefinder_std > 0.0 && rangefinder_std <= 10.0))
    return "rangefinder_std must be in (0, 10]";
  if (!(height_timeout_s > 0.0)) return "height_timeout must be > 0";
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
  PositionMeasurement tag = m;
  tag.kind = PositionMeasurement::kTag;
  add(tag, now);
}

void PadEstimator::addPadFix(double stamp, const Eigen::Vector3d& p, const Eigen::Matrix3d& cov) {
  if (config_.pad_static || !std::isfinite(stamp) || !p.allFinite() || !cov.allFinite()) return;
  if (pad_fix_.valid && stamp <= pad_fix_.stamp) return;  // the newest only
  pad_fix_ = {true, stamp, p, cov};
}

void PadEstimator::addVehicleFix(double stamp, const Eigen::Vector3d& p, const Eigen::Matrix3d& cov,
                                 double now) {
  PositionMeasurement m;
  m.kind = PositionMeasurement::kUwb;
  m.stamp = stamp;
  if (config_.pad_static) {
    m.position = config_.pad_static_position - p;
    m.covariance = cov;
  } else {
    if (!pad_fix_.valid || !(std::abs(stamp - pad_fix_.stamp) <= config_.uwb_pair_max_gap_s)) {
      return;  // no pad fix of this epoch: nothing relative to fuse
    }
    // The pad fix carried to the vehicle fix's stamp (10 Hz epochs of two tags need not
    // coincide: 0.05 s at 1.5 m/s is 7.5 cm).
    m.position = pad_fix_.p + pad_velocity_ * (stamp - pad_fix_.stamp) - p;
    m.covariance = pad_fix_.cov + cov;
  }
  add(m, now);  // invalid values (NaN, an indefinite covariance): the filter refuses them
}

void PadEstimator::addRange(double stamp, double range, const Eigen::Vector3d& beam, double now) {
  const double norm = beam.norm();
  if (!std::isfinite(range) || !beam.allFinite() || !(norm > 0.0)) return;
  const Eigen::Vector3d direction = beam / norm;
  const double cos_tilt = -direction.z();
  if (cos_tilt < kMinCosTilt) return;
  PositionMeasurement m;
  m.kind = PositionMeasurement::kHeight;
  m.stamp = stamp;
  // The point the beam met: cos_tilt x range below a level surface, and range x the
  // beam's horizontal part aside (at 4 m, a 10 deg tilt puts it 0.7 m from the vehicle).
  m.position = range * direction;
  m.covariance(2, 2) = std::pow(config_.rangefinder_std * cos_tilt, 2);
  if (stamp >= clearance_stamp_) {
    clearance_ = range * cos_tilt;
    clearance_stamp_ = stamp;
  }
  add(m, now);
}

void PadEstimator::add(const PositionMeasurement& m, double now) {
  // Behind a held measurement, one waits its turn: the filter fuses in stamp order best
  // (an older one after a newer one is replayed, which costs, but is right too).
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
  r.source = sourceOf(m.kind);
  r.stamp = m.stamp;
  r.result = filter_.addMeasurement(m, &r.innovation);
  reports_.push_back(r);
  using R = TargetFilter::Result;
  if (r.result == R::kFused || r.result == R::kStarted || r.result == R::kRestarted) {
    last_source_ = r.source;  // a held-off fix corrected its bias, not the pad
  }
  if (m.kind == PositionMeasurement::kHeight && r.innovation.compared &&
      m.stamp >= surface_drop_stamp_) {
    // innovation = -range - predicted z: the surface is farther than the pad by its negative.
    surface_drop_ = -r.innovation.innovation.x();
    surface_drop_stamp_ = m.stamp;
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
  if (filter_.initialised() && now - filter_.lastCorrectionStamp() > config_.prediction_timeout_s) {
    filter_.reset();
    expired_ = true;
    last_source_ = Source::kNone;
  }
  PadEstimate e;
  e.stamp = now;
  e.age = now - filter_.lastFusedStamp();        // inf without a tag pose
  e.uwb_age = now - filter_.lastUwbAgreement();  // fused in full or into its bias
  e.surface_drop = now - surface_drop_stamp_ <= config_.height_timeout_s
                       ? surface_drop_
                       : std::numeric_limits<double>::quiet_NaN();
  e.clearance = now - clearance_stamp_ <= config_.height_timeout_s
                    ? clearance_
                    : std::numeric_limits<double>::quiet_NaN();
  FilterState s;
  // Unconfirmed, the estimate may be one false detection: not a target yet.
  if (!filter_.confirmed() || !filter_.predict(now, &s)) return e;
  e.position_valid = true;
  e.source = last_source_;
  e.visible = e.age <= config_.visibility_timeout_s;
  e.position = s.x.segment<3>(kPos);
  e.velocity = s.x.segment<3>(kVel);
  e.pad_velocity = filter_.padVelocity(s);
  pad_velocity_ = e.pad_velocity;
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
