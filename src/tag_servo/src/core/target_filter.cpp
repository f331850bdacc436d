#include "tag_servo/target_filter.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace tag_servo {
namespace {

using Mat9 = Eigen::Matrix<double, 9, 9>;

// Beyond these a value is a driver's garbage, not a measurement: refused, so that the
// products in propagate() and update() cannot overflow into inf and NaN.
constexpr double kMaxPosition = 1e6;      // m, pad relative to the vehicle
constexpr double kMaxVariance = 1e12;     // m^2
constexpr double kMaxVehicleSpeed = 1e3;  // m/s, per axis

// A usable measurement: finite and within the bounds above, with a symmetric
// positive-definite covariance. A positive diagonal is not enough: an indefinite covariance
// would make the Joseph update's K R K^T term, and so the state's variances, negative.
bool validMeasurement(const PositionMeasurement& m) {
  if (!std::isfinite(m.stamp) || !m.position.allFinite() || !m.covariance.allFinite()) {
    return false;
  }
  if (m.position.cwiseAbs().maxCoeff() > kMaxPosition ||
      m.covariance.cwiseAbs().maxCoeff() > kMaxVariance) {
    return false;
  }
  const double scale = m.covariance.cwiseAbs().maxCoeff();
  if (!((m.covariance - m.covariance.transpose()).cwiseAbs().maxCoeff() <= 1e-9 * scale)) {
    return false;
  }
  const Eigen::LLT<Eigen::Matrix3d> llt(m.covariance);
  return llt.info() == Eigen::Success && m.covariance.diagonal().minCoeff() > 0.0;
}

// Covariance that the Singer acceleration's driving noise (spectral density j: da = -a/tau
// dt + dw) adds to one axis' [p v a] over dt: j * integral over s in [0, dt] of g(s) g(s)^T,
// g(s) the response of [p v a] at the end of the step to a unit impulse into a, s before it.
// Gauss-Legendre quadrature on sub-intervals of at most tau / 2 (at most 64 of them; beyond
// a few tau the integrand is a low-degree polynomial, integrated exactly): a sum of outer
// products with positive weights, so positive semi-definite for every dt. The white-jerk
// closed form used before is accurate only for dt well below tau and indefinite from about
// dt = tau / 2: after a gap in the detections it made the state's variances negative.
Eigen::Matrix3d singerNoise(double dt, double tau, double j) {
  static constexpr double kNode[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                      0.5384693101056831, 0.9061798459386640};
  static constexpr double kWeight[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                        0.4786286704993665, 0.2369268850561891};
  Eigen::Matrix3d q = Eigen::Matrix3d::Zero();
  if (!(dt > 0.0) || !(j > 0.0)) return q;
  const int intervals = static_cast<int>(std::clamp(std::ceil(2.0 * dt / tau), 1.0, 64.0));
  const double h = dt / intervals;
  for (int k = 0; k < intervals; ++k) {
    for (int i = 0; i < 5; ++i) {
      const double s = h * (k + 0.5 * (kNode[i] + 1.0));
      const double e = std::expm1(-s / tau);  // e^(-s/tau) - 1, exact for small s
      const Eigen::Vector3d g(tau * (s + tau * e), -tau * e, 1.0 + e);
      q.noalias() += (0.5 * h * kWeight[i] * j) * g * g.transpose();
    }
  }
  return q;
}

}  // namespace

std::string FilterConfig::invalidReason() const {
  if (!(accel_noise > 0.0)) return "accel_noise must be > 0";
  if (!(pad_accel_std >= 0.0)) return "pad_accel_std must be >= 0";
  if (!(pad_accel_tau_s > 0.0)) return "pad_accel_tau_s must be > 0";
  if (!(initial_velocity_std > 0.0)) return "initial_velocity_std must be > 0";
  if (!(gate_chi2 > 0.0)) return "gate_chi2 must be > 0";
  if (max_rejections < 1) return "max_rejections must be >= 1";
  if (!(history_s > 0.0)) return "history_s must be > 0";
  if (!(reset_timeout_s > 0.0)) return "reset_timeout_s must be > 0";
  return "";
}

const char* TargetFilter::name(Result r) {
  switch (r) {
    case Result::kFused:
      return "fused";
    case Result::kStarted:
      return "started";
    case Result::kRestarted:
      return "restarted";
    case Result::kGated:
      return "gated (innovation outlier)";
    case Result::kStale:
      return "stale (older than the history)";
    case Result::kDuplicate:
      return "duplicate capture stamp";
    case Result::kInvalid:
      return "invalid (non-finite or absurd value, or covariance not symmetric positive "
             "definite)";
  }
  return "?";
}

TargetFilter::TargetFilter(const FilterConfig& config) : config_(config) {}

void TargetFilter::reset() {
  history_.clear();
  candidate_count_ = 0;
}

double TargetFilter::lastFusedStamp() const {
  for (auto it = history_.rbegin(); it != history_.rend(); ++it) {
    if (it->fused) return it->m.stamp;
  }
  return -std::numeric_limits<double>::infinity();
}

void TargetFilter::addVehicleVelocity(double stamp, const Eigen::Vector3d& v) {
  if (!std::isfinite(stamp) || !v.allFinite() || v.cwiseAbs().maxCoeff() > kMaxVehicleSpeed) {
    return;
  }
  // Kept in stamp order: one sample stamped ahead must not block the later real ones.
  const auto at = std::lower_bound(velocity_.begin(), velocity_.end(), stamp,
                                   [](const auto& s, double x) { return s.first < x; });
  if (at != velocity_.end() && at->first == stamp) return;
  velocity_.emplace(at, stamp, v);
  prune();
}

double TargetFilter::newestVehicleVelocity() const {
  return velocity_.empty() ? -std::numeric_limits<double>::infinity() : velocity_.back().first;
}

bool TargetFilter::hasVehicleVelocityAt(double t, double max_gap_s) const {
  const auto hi = std::lower_bound(velocity_.begin(), velocity_.end(), t,
                                   [](const auto& s, double x) { return s.first < x; });
  if (hi == velocity_.end()) return false;
  if (hi->first == t) return true;
  return hi != velocity_.begin() && hi->first - (hi - 1)->first <= max_gap_s;
}

Eigen::Vector3d TargetFilter::velocityAt(double t) const {
  if (velocity_.empty()) return Eigen::Vector3d::Zero();
  if (t <= velocity_.front().first) return velocity_.front().second;
  if (t >= velocity_.back().first) return velocity_.back().second;
  const auto hi = std::lower_bound(velocity_.begin(), velocity_.end(), t,
                                   [](const auto& s, double x) { return s.first < x; });
  const auto lo = hi - 1;
  const double a = (t - lo->first) / (hi->first - lo->first);
  return (1.0 - a) * lo->second + a * hi->second;
}

Eigen::Vector3d TargetFilter::displacement(double t0, double t1) const {
  // Trapezoidal integral of the piecewise-linear velocity: exact for it.
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  double t = t0;
  Eigen::Vector3d v = velocityAt(t0);
  for (const auto& s : velocity_) {
    if (s.first <= t0) continue;
    if (s.first >= t1) break;
    d += 0.5 * (v + s.second) * (s.first - t);
    t = s.first;
    v = s.second;
  }
  d += 0.5 * (v + velocityAt(t1)) * (t1 - t);
  return d;
}

FilterState TargetFilter::start(const PositionMeasurement& m) const {
  FilterState s;
  s.stamp = m.stamp;
  s.x.setZero();
  s.x.head<3>() = m.position;
  s.P.setZero();
  s.P.topLeftCorner<3, 3>() = m.covariance;
  s.P.block<3, 3>(3, 3) =
      Eigen::Matrix3d::Identity() * config_.initial_velocity_std * config_.initial_velocity_std;
  s.P.bottomRightCorner<3, 3>() =
      Eigen::Matrix3d::Identity() * config_.pad_accel_std * config_.pad_accel_std;
  return s;
}

FilterState TargetFilter::propagate(const FilterState& s, double t) const {
  const double dt = t - s.stamp;
  FilterState o = s;
  o.stamp = t;
  if (dt <= 0.0) return o;
  // Eq. 18: X_k = A X_{k-1} + U_k. The pad keeps its velocity (eq. 11-12) up to its
  // Singer acceleration a (decaying as e^(-t/tau)), so the relative velocity changes by
  // the pad's velocity change minus the vehicle's (eq. 13) and the relative position by
  // the pad's motion minus the vehicle's actual displacement (eq. 14).
  const Eigen::Vector3d v0 = velocityAt(s.stamp);
  const Eigen::Vector3d dv = velocityAt(t) - v0;
  const Eigen::Vector3d ds = displacement(s.stamp, t) - v0 * dt;
  const double tau = config_.pad_accel_tau_s, decay = std::exp(-dt / tau);
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  Mat9 A = Mat9::Identity();
  A.block<3, 3>(0, 3) = I * dt;
  A.block<3, 3>(0, 6) = I * tau * (dt - tau * (1.0 - decay));
  A.block<3, 3>(3, 6) = I * tau * (1.0 - decay);
  A.block<3, 3>(6, 6) = I * decay;
  o.x = A * s.x;
  o.x.head<3>() -= ds;
  o.x.segment<3>(3) -= dv;
  // Discrete white-acceleration noise on [p v] (the paper's model), plus the Singer
  // acceleration's driving noise (spectral density 2 sigma^2 / tau), exact for any dt.
  const double q = config_.accel_noise * config_.accel_noise;
  const double j = 2.0 * config_.pad_accel_std * config_.pad_accel_std / tau;
  const double dt2 = dt * dt, dt3 = dt2 * dt;
  Eigen::Matrix3d axis = singerNoise(dt, tau, j);  // [p v a] of one axis
  axis(0, 0) += q * dt3 / 3.0;
  axis(0, 1) += q * dt2 / 2.0;
  axis(1, 0) += q * dt2 / 2.0;
  axis(1, 1) += q * dt;
  Mat9 Q;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) Q.block<3, 3>(3 * r, 3 * c) = I * axis(r, c);
  }
  o.P = A * s.P * A.transpose() + Q;
  return o;
}

bool TargetFilter::update(const FilterState& prior, const PositionMeasurement& m,
                          FilterState* out) const {
  // Eq. 19: Y = H X + R with H = [I 0].
  const Eigen::Vector3d innovation = m.position - prior.x.head<3>();
  const Eigen::Matrix3d S = prior.P.topLeftCorner<3, 3>() + m.covariance;
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(S);
  *out = prior;
  if (ldlt.info() != Eigen::Success) return false;
  const double chi2 = innovation.dot(ldlt.solve(innovation));
  if (!(chi2 <= config_.gate_chi2)) return false;  // NaN (an overflow) is gated too
  const Eigen::Matrix<double, 9, 3> PHt = prior.P.leftCols<3>();
  const Eigen::Matrix<double, 9, 3> K = ldlt.solve(PHt.transpose()).transpose();
  out->x = prior.x + K * innovation;
  // Joseph form keeps P symmetric positive definite.
  Mat9 IKH = Mat9::Identity();
  IKH.leftCols<3>() -= K;
  out->P = IKH * prior.P * IKH.transpose() + K * m.covariance * K.transpose();
  return true;
}

TargetFilter::Result TargetFilter::addMeasurement(const PositionMeasurement& m) {
  if (!validMeasurement(m)) return Result::kInvalid;
  if (!history_.empty() && m.stamp - lastFusedStamp() > config_.reset_timeout_s) {
    reset();  // a long loss: the old velocity says nothing any more
  }
  if (history_.empty()) {
    history_.push_back({m, start(m), true});
    return Result::kStarted;
  }
  const double newest = history_.back().m.stamp;
  if (m.stamp < newest - config_.history_s || m.stamp < history_.front().m.stamp) {
    return Result::kStale;
  }
  auto pos = std::upper_bound(history_.begin(), history_.end(), m.stamp,
                              [](double t, const Entry& e) { return t < e.m.stamp; });
  if ((pos - 1)->m.stamp == m.stamp) return Result::kDuplicate;

  Entry entry{m, {}, false};
  entry.fused = update(propagate((pos - 1)->posterior, m.stamp), m, &entry.posterior);
  if (entry.fused) {
    candidate_count_ = 0;  // the track is confirmed: what was gated were outliers
  } else if (pos == history_.end() && trackCandidate(m)) {
    // The gated detections agree with one another, not with the estimate: the estimate,
    // not the measurements, is wrong (the pad was swapped, the vehicle relocalised).
    reset();  // keeps candidate_ (only its count is cleared)
    history_.push_back({m, candidate_, true});
    return Result::kRestarted;
  }
  pos = history_.insert(pos, entry);
  // Replay every later measurement from the corrected state.
  for (auto it = pos + 1; it != history_.end(); ++it) {
    it->fused = update(propagate((it - 1)->posterior, it->m.stamp), it->m, &it->posterior);
  }
  prune();
  return entry.fused ? Result::kFused : Result::kGated;
}

bool TargetFilter::trackCandidate(const PositionMeasurement& m) {
  // A false detection (a decoded texture, a mismatched board tag) gives a pose anywhere;
  // a real jump gives poses that follow one motion. Track the gated detections as a
  // second hypothesis started on the first of them, and restart on it only when
  // max_rejections of them in a row fit it (its own gate): scattered outliers, however
  // many, keep restarting the hypothesis instead of replacing the estimate.
  FilterState next;
  if (candidate_count_ > 0 && m.stamp > candidate_.stamp &&
      m.stamp - candidate_.stamp <= config_.history_s &&
      update(propagate(candidate_, m.stamp), m, &next)) {
    candidate_ = next;
    ++candidate_count_;
  } else {
    candidate_ = start(m);
    candidate_count_ = 1;
  }
  return candidate_count_ >= config_.max_rejections;
}

void TargetFilter::prune() {
  if (!history_.empty()) {
    const double oldest = history_.back().m.stamp - config_.history_s;
    while (history_.size() > 1 && history_[1].m.stamp < oldest) history_.pop_front();
  }
  // Keep the velocity samples the oldest kept state, or a restart at a capture up to
  // history_s old, still integrates over.
  if (velocity_.empty()) return;
  double keep_from = velocity_.back().first - config_.history_s;
  if (!history_.empty()) keep_from = std::min(keep_from, history_.front().m.stamp);
  while (velocity_.size() > 2 && velocity_[1].first <= keep_from) velocity_.pop_front();
}

bool TargetFilter::predict(double t, FilterState* out) const {
  if (history_.empty()) return false;
  *out = propagate(history_.back().posterior, std::max(t, history_.back().m.stamp));
  return true;
}

Eigen::Vector3d TargetFilter::padVelocity(const FilterState& s) const {
  return s.x.segment<3>(3) + velocityAt(s.stamp);
}

bool TargetFilter::expire(double now) {
  if (history_.empty() || now - lastFusedStamp() <= config_.reset_timeout_s) return false;
  reset();
  return true;
}

}  // namespace tag_servo
