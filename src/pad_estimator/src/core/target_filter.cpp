#include "pad_estimator/target_filter.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <unsupported/Eigen/MatrixFunctions>

namespace pad_estimator {
namespace {

using MatX = Eigen::Matrix<double, kStates, kStates>;
using VecX = Eigen::Matrix<double, kStates, 1>;
// A measurement's model, z = H x + noise of covariance R: up to three rows (fixed maximum
// sizes, so no allocation).
using MatH = Eigen::Matrix<double, Eigen::Dynamic, kStates, Eigen::RowMajor, 3, kStates>;
using MatS = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3>;
using VecZ = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>;
using MatK = Eigen::Matrix<double, kStates, Eigen::Dynamic, 0, kStates, 3>;
struct Observation {
  MatH H;
  VecZ z;
  MatS R;
};

// Tag pose: the relative position. UWB fix: the relative position plus the fix's bias.
// Height: the relative z.
Observation observation(const PositionMeasurement& m) {
  Observation o;
  if (m.kind == PositionMeasurement::kHeight) {
    o.H = MatH::Zero(1, kStates);
    o.H(0, kPos + 2) = 1.0;
    o.z = VecZ::Constant(1, m.position.z());
    o.R = MatS::Constant(1, 1, m.covariance(2, 2));
    return o;
  }
  o.H = MatH::Zero(3, kStates);
  o.H.block<3, 3>(0, kPos).setIdentity();
  if (m.kind == PositionMeasurement::kUwb) o.H.block<3, 3>(0, kBias).setIdentity();
  o.z = m.position;
  o.R = m.covariance;
  return o;
}

// Gate on the 1-dof heading innovation (chi-square, 99.9 %), as gate_chi2 is on the
// position's 3 dof.
constexpr double kYawGateChi2 = 10.83;
// Largest heading variance believed (rad^2): beyond it a heading says nothing. Largest
// heading accepted (rad): a driver's angle may be unwrapped, but not absurd.
constexpr double kMaxYawVariance = 1e6;
constexpr double kMaxYaw = 1e3;
// Smallest model probability kept: a model ruled out by one odd detection must still be
// able to win the next ones back.
constexpr double kMinModelProbability = 1e-6;

// Beyond these a value is a driver's garbage, not a measurement: refused, so that the
// products in propagate() and update() cannot overflow into inf and NaN.
constexpr double kMaxPosition = 1e6;      // m, pad relative to the vehicle
constexpr double kMaxVariance = 1e12;     // m^2
constexpr double kMaxVehicleSpeed = 1e3;  // m/s, per axis

// A usable measurement: finite and within the bounds above, with a symmetric
// positive-definite covariance. A positive diagonal is not enough: an indefinite covariance
// would make the Joseph update's K R K^T term, and so the state's variances, negative.
bool validMeasurement(const PositionMeasurement& m) {
  if (m.kind == PositionMeasurement::kHeight) {
    const double var = m.covariance(2, 2);
    return std::isfinite(m.stamp) && m.position.allFinite() &&
           m.position.cwiseAbs().maxCoeff() <= kMaxPosition && std::isfinite(var) && var > 0.0 &&
           var <= kMaxVariance;
  }
  if (m.kind == PositionMeasurement::kTag &&
      !(std::isfinite(m.surface_radius) && m.surface_radius >= 0.0 &&
        m.surface_radius <= kMaxPosition)) {
    return false;
  }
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
  if (m.kind == PositionMeasurement::kTag && m.has_yaw &&
      !(std::isfinite(m.yaw) && std::abs(m.yaw) <= kMaxYaw && m.yaw_variance > 0.0 &&
        m.yaw_variance <= kMaxYawVariance)) {
    return false;
  }
  const Eigen::LLT<Eigen::Matrix3d> llt(m.covariance);
  return llt.info() == Eigen::Success && m.covariance.diagonal().minCoeff() > 0.0;
}

// Horizontal rotation by theta, and the integral of the rotation at a constant rate
// over the step: Phi = int_0^dt R(theta s / dt) ds = dt [[S, -C], [C, S]] with
// S = sin(theta) / theta, C = (1 - cos(theta)) / theta (a velocity turning at a constant
// rate moves the pad by Phi u, an arc). dPhi is its derivative in theta.
struct Turn {
  Eigen::Matrix2d R, Phi, dR, dPhi;
};
Turn turn(double theta, double dt) {
  const double c = std::cos(theta), s = std::sin(theta), t2 = theta * theta;
  double S, C, dS, dC;
  if (std::abs(theta) < 1e-3) {  // series: the closed forms lose every digit near 0
    S = 1.0 - t2 / 6.0 + t2 * t2 / 120.0;
    C = theta / 2.0 - theta * t2 / 24.0;
    dS = -theta / 3.0 + theta * t2 / 30.0;
    dC = 0.5 - t2 / 8.0;
  } else {
    S = s / theta;
    C = (1.0 - c) / theta;
    dS = (theta * c - s) / t2;
    dC = (theta * s - (1.0 - c)) / t2;
  }
  Turn r;
  r.R << c, -s, s, c;
  r.dR << -s, -c, c, -s;
  r.Phi << S, -C, C, S;
  r.Phi *= dt;
  r.dPhi << dS, -dC, dC, dS;
  r.dPhi *= dt;
  return r;
}

// How one axis' pad acceleration a and jerk j, over dt, move themselves and the position
// and velocity: [a j] -> M [a j], p += cp . [a j], v += cv . [a j]. The steady model has
// none (all zero), the Singer one a decaying acceleration and no jerk, a sway model the
// oscillator a' = j, j' = -w^2 a - 2 zeta w j.
struct AccelerationChain {
  Eigen::Matrix2d M = Eigen::Matrix2d::Zero();
  Eigen::RowVector2d cp = Eigen::RowVector2d::Zero(), cv = Eigen::RowVector2d::Zero();
};

// The continuous model of one axis' acceleration chain: what drives it and how strongly.
struct AccelerationModel {
  enum Kind { kNone, kSinger, kSway } kind = kNone;
  double tau = 1.0;      // Singer: correlation time, s
  double w = 1.0;        // sway: natural angular frequency, rad/s
  double zeta = 0.1;     // sway: damping ratio
  double density = 0.0;  // spectral density of the noise driving a (Singer) or j (sway)
  // Longest quadrature sub-interval: the integrand must be smooth over it.
  double smoothTime() const {
    return kind == kSway ? std::min(2.0 * M_PI / w / 8.0, 0.5 / (zeta * w)) : 0.5 * tau;
  }
};

AccelerationChain chain(const AccelerationModel& m, double dt) {
  AccelerationChain c;
  if (m.kind == AccelerationModel::kSinger) {
    const double e = std::expm1(-dt / m.tau);  // e^(-dt/tau) - 1, exact for small dt
    c.M(0, 0) = 1.0 + e;
    c.cp(0) = m.tau * (dt + m.tau * e);
    c.cv(0) = -m.tau * e;
  } else if (m.kind == AccelerationModel::kSway) {
    // [p v a j]' = F [p v a j]; its transition exp(F dt) holds every coefficient.
    Eigen::Matrix4d F = Eigen::Matrix4d::Zero();
    F(0, 1) = 1.0;
    F(1, 2) = 1.0;
    F(2, 3) = 1.0;
    F(3, 2) = -m.w * m.w;
    F(3, 3) = -2.0 * m.zeta * m.w;
    const Eigen::Matrix4d E = (F * dt).exp();
    c.M = E.bottomRightCorner<2, 2>();
    c.cp = E.block<1, 2>(0, 2);
    c.cv = E.block<1, 2>(1, 2);
  }
  return c;
}

// Covariance that the acceleration chain's driving noise (density q into a for the Singer
// model, into j for a sway) adds to one axis' [p v a j] over dt: q * integral over s in
// [0, dt] of g(s) g(s)^T, g(s) the response of [p v a j] at the end of the step to a unit
// impulse s before it (the chain's coefficients over s, applied to the impulse).
// Gauss-Legendre quadrature on sub-intervals over which g is smooth (at most 64 of them;
// beyond that the Singer integrand is a low-degree polynomial, integrated exactly): a sum
// of outer products with positive weights, so positive semi-definite for every dt. The
// white-jerk closed form used before is accurate only for dt well below tau and indefinite
// from about dt = tau / 2: after a gap in the detections it made the state's variances
// negative.
Eigen::Matrix4d drivenNoise(const AccelerationModel& m, double dt) {
  static constexpr double kNode[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                      0.5384693101056831, 0.9061798459386640};
  static constexpr double kWeight[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                        0.4786286704993665, 0.2369268850561891};
  Eigen::Matrix4d q = Eigen::Matrix4d::Zero();
  if (!(dt > 0.0) || !(m.density > 0.0) || m.kind == AccelerationModel::kNone) return q;
  const Eigen::Vector2d impulse =
      m.kind == AccelerationModel::kSinger ? Eigen::Vector2d(1.0, 0.0) : Eigen::Vector2d(0.0, 1.0);
  const int intervals = static_cast<int>(std::clamp(std::ceil(dt / m.smoothTime()), 1.0, 64.0));
  const double h = dt / intervals;
  for (int k = 0; k < intervals; ++k) {
    for (int i = 0; i < 5; ++i) {
      const double s = h * (k + 0.5 * (kNode[i] + 1.0));
      const AccelerationChain c = chain(m, s);
      Eigen::Vector4d g;
      g << c.cp.dot(impulse), c.cv.dot(impulse), c.M * impulse;
      q.noalias() += (0.5 * h * kWeight[i] * m.density) * g * g.transpose();
    }
  }
  return q;
}

// Covariance of a Gauss-Markov process of correlation time tau and driving density j, and
// its integral, over dt ([integral, value]): the heading and yaw rate.
Eigen::Matrix2d gaussMarkovNoise(double dt, double tau, double j) {
  AccelerationModel m;
  m.kind = AccelerationModel::kSinger;
  m.tau = tau;
  m.density = j;
  return drivenNoise(m, dt).block<2, 2>(1, 1);
}

// x with its heading taken within pi of `reference`'s: the models keep their headings
// unwrapped, and two of them may have wrapped a heading near pi differently.
VecX headingAligned(const VecX& x, const VecX& reference) {
  VecX aligned = x;
  aligned(kYaw) = reference(kYaw) + std::remainder(x(kYaw) - reference(kYaw), 2.0 * M_PI);
  return aligned;
}

// Mean and covariance (spread included) of the states weighted by `weights` (summing to 1);
// the flags and stamp are the first's.
FilterState mixed(const std::vector<FilterState>& states, const std::vector<double>& weights,
                  const VecX& reference) {
  FilterState out = states[0];
  out.x.setZero();
  for (std::size_t i = 0; i < states.size(); ++i) {
    out.x += weights[i] * headingAligned(states[i].x, reference);
  }
  out.P.setZero();
  for (std::size_t i = 0; i < states.size(); ++i) {
    const VecX d = headingAligned(states[i].x, reference) - out.x;
    out.P += weights[i] * (states[i].P + d * d.transpose());
  }
  return out;
}

}  // namespace

std::string FilterConfig::invalidReason() const {
  if (!(accel_noise > 0.0)) return "accel_noise must be > 0";
  if (!(pad_accel_std >= 0.0)) return "pad_accel_std must be >= 0";
  if (!(pad_accel_tau_s > 0.0)) return "pad_accel_tau_s must be > 0";
  if (!(pad_yaw_rate_std >= 0.0 && pad_yaw_rate_std <= 10.0)) {
    return "pad_yaw_rate_std must be in [0, 10] rad/s";
  }
  if (!(pad_yaw_rate_tau_s > 0.0)) return "pad_yaw_rate_tau_s must be > 0";
  if (!(maneuver_switch_s >= 0.0 && maneuver_switch_s <= 1e6)) {
    return "maneuver_switch_s must be in [0, 1e6] s";
  }
  if (maneuver_switch_s > 0.0 && !(steady_accel_noise > 0.0 && steady_accel_noise <= accel_noise)) {
    return "steady_accel_noise must be in (0, accel_noise] (the steady model is the quieter)";
  }
  if (maneuver_switch_s > 0.0 && !(pad_accel_std > 0.0)) {
    return "maneuver_switch_s > 0 needs pad_accel_std > 0 (the steady model is the other one "
           "without its acceleration)";
  }
  if (!(sway_models >= 0 && sway_models <= 16)) return "sway_models must be in [0, 16]";
  if (sway_models > 0) {
    if (!(maneuver_switch_s > 0.0)) {
      return "sway_models > 0 needs maneuver_switch_s > 0 (the sway models are mixed by the IMM)";
    }
    if (!(sway_period_min_s > 0.0 && sway_period_max_s >= sway_period_min_s &&
          sway_period_max_s <= 1e3)) {
      return "sway_period_min_s and sway_period_max_s must satisfy 0 < min <= max <= 1000 s";
    }
    if (!(sway_accel_std > 0.0 && sway_accel_std <= 100.0)) {
      return "sway_accel_std must be in (0, 100] m/s^2";
    }
    if (!(sway_damping > 0.0 && sway_damping < 1.0)) return "sway_damping must be in (0, 1)";
  }
  if (!(initial_velocity_std > 0.0)) return "initial_velocity_std must be > 0";
  if (!(vehicle_velocity_std >= 0.0 && vehicle_velocity_std <= 10.0)) {
    return "vehicle_velocity_std must be in [0, 10] m/s";
  }
  if (!(gate_chi2 > 0.0)) return "gate_chi2 must be > 0";
  if (max_rejections < 1) return "max_rejections must be >= 1";
  if (!(history_s > 0.0)) return "history_s must be > 0";
  if (!(reset_timeout_s > 0.0)) return "reset_timeout_s must be > 0";
  if (!(confirm_window_s >= 0.0) || !(confirm_window_s <= history_s)) {
    return "confirm_window_s must be in [0, history_s]";
  }
  if (!(uwb_bias_std >= 0.0 && uwb_bias_std <= 100.0)) return "uwb_bias_std must be in [0, 100] m";
  if (!(uwb_bias_tau_s > 0.0)) return "uwb_bias_tau_s must be > 0";
  if (!(uwb_gate_chi2 > 0.0)) return "uwb_gate_chi2 must be > 0";
  if (!(height_gate_chi2 > 0.0)) return "height_gate_chi2 must be > 0";
  if (!(uwb_tag_holdoff_s >= 0.0 && uwb_tag_holdoff_s <= 60.0)) {
    return "uwb_tag_holdoff_s must be in [0, 60] s";
  }
  return "";
}

double FilterConfig::swayPeriod(int k) const {
  if (sway_models <= 1) return sway_period_min_s;
  return sway_period_min_s * std::pow(sway_period_max_s / sway_period_min_s,
                                      static_cast<double>(k) / (sway_models - 1));
}

namespace {
// Each result's one-word key (EstimatorInnovation.result) and its sentence for the log, in
// the order of TargetFilter::Result.
struct ResultText {
  const char* key;
  const char* sentence;
};
constexpr ResultText kResultText[TargetFilter::kResults] = {
    {"fused", "fused"},
    {"started", "started"},
    {"restarted", "restarted"},
    {"gated", "gated (innovation outlier)"},
    {"stale", "stale (older than the history)"},
    {"duplicate", "duplicate capture stamp"},
    {"invalid",
     "invalid (non-finite or absurd value, or covariance not symmetric positive definite)"},
    {"no_estimate", "no estimate to correct (a height before any tag pose or UWB fix)"},
    {"held_off", "held off (a UWB fix within uwb_tag_holdoff of a fused tag pose)"},
    {"off_pad", "not taken for the pad (the beam may have met the surface beside it)"},
    {"unconfirmed",
     "held until a second tag pose fits it (the first on an estimate only UWB holds)"},
};
}  // namespace

const char* TargetFilter::name(Result r) {
  const int i = static_cast<int>(r);
  return i >= 0 && i < kResults ? kResultText[i].sentence : "?";
}

const char* TargetFilter::key(Result r) {
  const int i = static_cast<int>(r);
  return i >= 0 && i < kResults ? kResultText[i].key : "?";
}

TargetFilter::TargetFilter(const FilterConfig& config) : config_(config) {
  last_fused_.fill(-std::numeric_limits<double>::infinity());
  // The generator of the model switches. The pad leaves steady motion at rate
  // 1 / maneuver_switch_s, into any of the moving models alike, and leaves each moving model
  // at that rate back to steady motion, and at that rate again into another moving one (a
  // sway of another period, or a Singer manoeuvre): however many sway models there are,
  // the pad moves or stands as often as with two models, and with two the chain is theirs
  // (a symmetric switch at 1 / maneuver_switch_s).
  const int n = models();
  switch_rates_ = Eigen::MatrixXd::Zero(n, n);
  if (!mixesModels()) return;
  const double rate = 1.0 / config_.maneuver_switch_s;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i == j) continue;
      if (i == kSteady) {
        switch_rates_(i, j) = rate / (n - 1);
      } else if (j == kSteady) {
        switch_rates_(i, j) = rate;
      } else {
        switch_rates_(i, j) = rate / (n - 2);
      }
    }
    switch_rates_(i, i) = -switch_rates_.row(i).sum();
  }
}

void TargetFilter::reset() {
  history_.clear();
  candidate_count_ = 0;
  track_detections_ = 0;
  uwb_fused_ = false;
  last_fused_.fill(-std::numeric_limits<double>::infinity());
  last_uwb_agreement_ = -std::numeric_limits<double>::infinity();
  has_pending_tag_ = false;
}

double TargetFilter::lastFused(PositionMeasurement::Kind kind) const { return last_fused_[kind]; }

void TargetFilter::noteFused(const Entry& e) {
  if (!e.fused) return;
  last_fused_[e.m.kind] = std::max(last_fused_[e.m.kind], e.m.stamp);
  if (e.m.kind == PositionMeasurement::kUwb) {
    last_uwb_agreement_ = std::max(last_uwb_agreement_, e.m.stamp);
  }
}

double TargetFilter::lastFusedStamp() const { return lastFused(PositionMeasurement::kTag); }

double TargetFilter::lastCorrectionStamp() const {
  return std::max(lastFused(PositionMeasurement::kTag), lastFused(PositionMeasurement::kUwb));
}

double TargetFilter::gate(PositionMeasurement::Kind kind) const {
  switch (kind) {
    case PositionMeasurement::kTag:
      return config_.gate_chi2;
    case PositionMeasurement::kUwb:
      return config_.uwb_gate_chi2;
    case PositionMeasurement::kHeight:
      return config_.height_gate_chi2;
  }
  return config_.gate_chi2;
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

double TargetFilter::velocitySampleInterval() const {
  if (velocity_.empty()) return 0.0;
  if (velocity_.size() == 1) return std::numeric_limits<double>::infinity();
  return (velocity_.back().first - velocity_.front().first) /
         static_cast<double>(velocity_.size() - 1);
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
  // The UWB fix's bias is unknown at the start (zero-mean, its steady-state spread). A fix
  // measures position + bias: the position it gives is off by minus the bias.
  const double bias_var = config_.uwb_bias_std * config_.uwb_bias_std;
  const Eigen::Matrix3d B = Eigen::Matrix3d::Identity() * bias_var;
  s.P.block<3, 3>(kBias, kBias) = B;
  if (m.kind == PositionMeasurement::kUwb) {
    s.P.topLeftCorner<3, 3>() += B;
    s.P.block<3, 3>(kPos, kBias) = -B;
    s.P.block<3, 3>(kBias, kPos) = -B;
  }
  s.P.block<3, 3>(3, 3) =
      Eigen::Matrix3d::Identity() * config_.initial_velocity_std * config_.initial_velocity_std;
  s.P.block<3, 3>(kAcc, kAcc) =
      Eigen::Matrix3d::Identity() * config_.pad_accel_std * config_.pad_accel_std;
  if (estimatesHeading()) {
    // An unseen heading is anywhere: its variance covers the circle, and the first
    // measured one replaces it.
    const bool yaw = m.kind == PositionMeasurement::kTag && m.has_yaw;
    s.heading_observed = yaw;
    s.x(kYaw) = yaw ? m.yaw : 0.0;
    s.P(kYaw, kYaw) = yaw ? m.yaw_variance : M_PI * M_PI;
    s.P(kYawRate, kYawRate) = config_.pad_yaw_rate_std * config_.pad_yaw_rate_std;
  }
  return s;
}

TargetFilter::Mixture TargetFilter::startMixture(const FilterState& s) const {
  Mixture m;
  m.model.assign(models(), s);
  m.probability.assign(models(), 0.0);
  m.probability[kManeuvering] = 1.0;
  if (!mixesModels()) return m;
  FilterState& steady = m.model[kSteady];
  steady.x.segment<3>(kAcc).setZero();
  steady.P.middleRows<3>(kAcc).setZero();
  steady.P.middleCols<3>(kAcc).setZero();
  for (int k = 0; k < config_.sway_models; ++k) {
    // The sway's acceleration and jerk at their steady-state spread (var j = w^2 var a).
    FilterState& sway = m.model[kFirstSway + k];
    const double w = 2.0 * M_PI / config_.swayPeriod(k), var = std::pow(config_.sway_accel_std, 2);
    sway.P.block<3, 3>(kAcc, kAcc) = Eigen::Matrix3d::Identity() * var;
    sway.P.block<3, 3>(kJerk, kJerk) = Eigen::Matrix3d::Identity() * w * w * var;
  }
  m.probability.assign(models(), 1.0 / models());  // nothing yet says which
  return m;
}

FilterState TargetFilter::propagate(const FilterState& s, double t, int model) const {
  const double dt = t - s.stamp;
  FilterState o = s;
  o.stamp = t;
  if (dt <= 0.0) return o;
  // Eq. 18: X_k = A X_{k-1} + U_k. The pad keeps its velocity (eq. 11-12), turned by its
  // yaw rate, up to its own acceleration a (the model's: none, a Singer acceleration
  // decaying as e^(-t/tau), or a sway's oscillating one), so the relative velocity changes
  // by the pad's velocity change minus the vehicle's (eq. 13) and the relative position by
  // the pad's motion minus the vehicle's actual displacement (eq. 14). Over the step the
  // yaw rate decays as a Gauss-Markov process does; the turn is taken at its mean rate
  // (theta / dt), the acceleration unturned (their product, theta * a * dt, is second order).
  const Eigen::Vector3d v0 = velocityAt(s.stamp), v1 = velocityAt(t);
  const Eigen::Vector3d moved = displacement(s.stamp, t);
  AccelerationModel am;  // the steady model's pad has no acceleration but its turn
  if (model == kManeuvering) {
    am.kind = AccelerationModel::kSinger;
    am.tau = config_.pad_accel_tau_s;
    am.density = 2.0 * config_.pad_accel_std * config_.pad_accel_std / am.tau;
  } else if (model >= kFirstSway) {
    // A damped oscillator x'' + 2 zeta w x' + w^2 x = n of density q has var x =
    // q / (4 zeta w^3).
    am.kind = AccelerationModel::kSway;
    am.w = 2.0 * M_PI / config_.swayPeriod(model - kFirstSway);
    am.zeta = config_.sway_damping;
    am.density = 4.0 * am.zeta * std::pow(am.w, 3) * std::pow(config_.sway_accel_std, 2);
  }
  const AccelerationChain c = chain(am, dt);
  const double tau_w = config_.pad_yaw_rate_tau_s, decay_w = std::exp(-dt / tau_w);
  const double cw = tau_w * (1.0 - decay_w);  // heading change per unit yaw rate
  const double theta = estimatesHeading() ? cw * s.x(kYawRate) : 0.0;
  const Turn r = turn(theta, dt);
  const Eigen::Vector3d u = s.x.segment<3>(kVel) + v0;  // the pad's own velocity
  const Eigen::Vector3d a = s.x.segment<3>(kAcc), jerk = s.x.segment<3>(kJerk);
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d R = I, Phi = I * dt;
  R.topLeftCorner<2, 2>() = r.R;
  Phi.topLeftCorner<2, 2>() = r.Phi;

  o.x.segment<3>(kPos) = s.x.segment<3>(kPos) + Phi * u + c.cp(0) * a + c.cp(1) * jerk - moved;
  o.x.segment<3>(kVel) = R * u + c.cv(0) * a + c.cv(1) * jerk - v1;
  o.x.segment<3>(kAcc) = c.M(0, 0) * a + c.M(0, 1) * jerk;
  o.x.segment<3>(kJerk) = c.M(1, 0) * a + c.M(1, 1) * jerk;
  o.x(kYaw) = s.x(kYaw) + theta;
  o.x(kYawRate) = decay_w * s.x(kYawRate);
  // The UWB fix's bias: a random walk, independent of the rest (its estimate does not
  // drift back to zero over a blind second, which would pull the pad towards the fixes).

  MatX A = MatX::Identity();
  A.block<3, 3>(kPos, kVel) = Phi;
  A.block<3, 3>(kVel, kVel) = R;
  const int chain_index[2] = {kAcc, kJerk};
  for (int k = 0; k < 2; ++k) {
    A.block<3, 3>(kPos, chain_index[k]) = I * c.cp(k);
    A.block<3, 3>(kVel, chain_index[k]) = I * c.cv(k);
    for (int l = 0; l < 2; ++l) A.block<3, 3>(chain_index[l], chain_index[k]) = I * c.M(l, k);
  }
  if (estimatesHeading()) {
    // The position and velocity through the turn they took: d/d(yaw_rate) = d/d(theta) * cw.
    A.block<2, 1>(kPos, kYawRate) = cw * r.dPhi * u.head<2>();
    A.block<2, 1>(kVel, kYawRate) = cw * r.dR * u.head<2>();
    A(kYaw, kYawRate) = cw;
    A(kYawRate, kYawRate) = decay_w;
  }

  // Discrete white-acceleration noise on [p v] (the paper's model), plus the acceleration
  // chain's driving noise, exact for any dt.
  // The steady and sway models take the quiet white acceleration, the Singer model the
  // free one. A sway model holds its sinusoid in the oscillator; white noise on top only
  // loosens it, and at each zero crossing of the sway's acceleration, where it and the
  // steady model predict alike, the looser model loses on likelihood: the steady model
  // took the mixture for half a second at every crossing, with an acceleration of zero,
  // and the pad's was 0.15 m/s^2 when it gave way (random_100 of eval-random seed 1:
  // 9.8 cm at a blind touchdown). As quiet as the steady model, the sway models keep it
  // through the crossings (gtest AQuietSwayModelKeepsTheSwayThroughItsZeroCrossings).
  const double white = model == kManeuvering ? config_.accel_noise : config_.steady_accel_noise;
  const double q = white * white;
  const double dt2 = dt * dt, dt3 = dt2 * dt;
  Eigen::Matrix4d axis = drivenNoise(am, dt);  // [p v a j] of one axis
  axis(0, 0) += q * dt3 / 3.0;
  axis(0, 1) += q * dt2 / 2.0;
  axis(1, 0) += q * dt2 / 2.0;
  axis(1, 1) += q * dt;
  const int axis_index[4] = {kPos, kVel, kAcc, kJerk};
  MatX Q = MatX::Zero();
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 4; ++col) {
      Q.block<3, 3>(axis_index[row], axis_index[col]) = I * axis(row, col);
    }
  }
  // The vehicle's displacement (eq. 14) is the trapezoid integral of its velocity samples,
  // each off by vehicle_velocity_std at random: over dt its variance grows by std^2 x dt x
  // the sample interval (a random walk; std^2 dt^2 when dt is within one interval). Without it
  // the predicted position was too sure where a detection is good to the millimetre: at
  // 15 Hz, SITL's 0.02 m/s at 30 Hz moves the prediction by about 1 mm per image, against
  // 0.1 mm from the steady model's own noise, and one image's likelihood could hand the
  // steady model the mixture and drop the sway's acceleration just before a blind descent
  // (narrow_camera_sway: -0.18 to -0.01 m/s^2 at the last detection, 20 cm off at the
  // contact). With it that scenario landed 10 of 10 within 5.4 cm, without 9 of 10 within
  // 9.7 (docs/results.md, 2026-12-24, morning).
  const double input = config_.vehicle_velocity_std;
  Q.block<3, 3>(kPos, kPos) += I * (input * input * dt * std::min(dt, velocitySampleInterval()));
  if (estimatesHeading()) {
    // The yaw rate is Gauss-Markov like the Singer acceleration, and the heading is its
    // integral as the velocity is the acceleration's.
    const double jw = 2.0 * config_.pad_yaw_rate_std * config_.pad_yaw_rate_std / tau_w;
    Q.block<2, 2>(kYaw, kYaw) = gaussMarkovNoise(dt, tau_w, jw);
  }
  // Its spread grows by 2 std^2 per correlation time (as a Gauss-Markov process of that std
  // and time does at first).
  Q.block<3, 3>(kBias, kBias) =
      I * (2.0 * config_.uwb_bias_std * config_.uwb_bias_std / config_.uwb_bias_tau_s * dt);
  o.P = A * s.P * A.transpose() + Q;
  return o;
}

TargetFilter::Mixture TargetFilter::propagate(const Mixture& s, double t) const {
  Mixture o = s;
  if (!mixesModels()) {
    o.model[kManeuvering] = propagate(s.model[kManeuvering], t);
    return o;
  }
  // The pad switches model as a continuous-time Markov chain (switchRates()); over dt it
  // moves from model i to j with probability exp(G dt)(i, j).
  const int n = models();
  const double dt = std::max(t - s.model[kSteady].stamp, 0.0);
  const Eigen::MatrixXd switched = (switch_rates_ * dt).exp();
  std::vector<double> w(n);
  for (int j = 0; j < n; ++j) {
    // Interaction: model j starts from the models weighted by the chance that the pad is
    // in j now having been in i.
    double c = 0.0;
    for (int i = 0; i < n; ++i) {
      w[i] = switched(i, j) * s.probability[i];
      c += w[i];
    }
    for (double& wi : w) wi = c > 0.0 ? wi / c : 0.0;
    if (!(c > 0.0)) w[j] = 1.0;
    o.model[j] = propagate(mixed(s.model, w, s.model[j].x), t, j);
    o.probability[j] = c;
  }
  return o;
}

FilterState TargetFilter::combine(const Mixture& s) const {
  if (!mixesModels()) return s.model[kManeuvering];
  const int likeliest = static_cast<int>(
      std::max_element(s.probability.begin(), s.probability.end()) - s.probability.begin());
  FilterState out = mixed(s.model, s.probability, s.model[likeliest].x);
  out.x(kYaw) = std::remainder(out.x(kYaw), 2.0 * M_PI);
  out.maneuver_probability = 1.0 - s.probability[kSteady];
  out.sway_probability = 0.0;
  out.sway_period_s = 0.0;
  double likeliest_sway = 0.0;
  for (int k = 0; k < config_.sway_models; ++k) {
    const double p = s.probability[kFirstSway + k];
    out.sway_probability += p;
    if (p > likeliest_sway) {
      likeliest_sway = p;
      out.sway_period_s = config_.swayPeriod(k);
    }
  }
  return out;
}

bool TargetFilter::update(const Mixture& prior, const PositionMeasurement& m, Mixture* out) const {
  *out = prior;
  if (m.kind == PositionMeasurement::kHeight && !onPad(combine(prior), m)) return false;
  if (!mixesModels()) {
    return update(prior.model[kManeuvering], m, &out->model[kManeuvering]);
  }
  const int n = models();
  if (m.kind != PositionMeasurement::kTag) {
    // The models differ in how the pad moves horizontally, which only the tag poses see
    // well: a UWB fix (decimetres) or a height (the vertical) would weigh them on noise.
    // Each model takes it or gates it on its own; the weights stay.
    bool inside = false;
    for (int j = 0; j < n; ++j) inside |= update(prior.model[j], m, &out->model[j]);
    if (!inside) *out = prior;
    return inside;
  }
  // Fused when any model accepts it; then all take it (one that would have gated it loses
  // its weight instead), and each is reweighted by its likelihood.
  std::vector<double> log_likelihood(n, -std::numeric_limits<double>::infinity());
  bool inside = false;
  for (int j = 0; j < n; ++j) {
    inside |= update(prior.model[j], m, &out->model[j], &log_likelihood[j]);
  }
  if (!inside) {
    *out = prior;
    return false;
  }
  const double best = *std::max_element(log_likelihood.begin(), log_likelihood.end());
  double sum = 0.0;
  for (int j = 0; j < n; ++j) {
    out->probability[j] = prior.probability[j] * std::exp(log_likelihood[j] - best);
    sum += out->probability[j];
  }
  for (int j = 0; j < n; ++j) {
    out->probability[j] = std::max(sum > 0.0 ? out->probability[j] / sum : prior.probability[j],
                                   kMinModelProbability);
  }
  sum = 0.0;
  for (double pj : out->probability) sum += pj;
  for (double& pj : out->probability) pj /= sum;
  return true;
}

bool TargetFilter::update(const FilterState& prior, const PositionMeasurement& m, FilterState* out,
                          double* log_likelihood) const {
  // Eq. 19: Y = H X + R; for a tag pose H = [I 0] (observation()).
  const Observation o = observation(m);
  const VecZ innovation = o.z - o.H * prior.x;
  const MatK PHt = prior.P * o.H.transpose();
  const MatS S = o.H * PHt + o.R;
  const Eigen::LDLT<MatS> ldlt(S);
  *out = prior;
  if (ldlt.info() != Eigen::Success) return false;
  const double chi2 = innovation.dot(ldlt.solve(innovation));
  if (!std::isfinite(chi2)) return false;  // an overflow: nothing to fuse
  const bool inside = chi2 <= gate(m.kind);
  if (log_likelihood) {
    // Up to the constant the models share: -1/2 (chi2 + ln det S).
    *log_likelihood = -0.5 * (chi2 + std::log(ldlt.vectorD().prod()));
  } else if (!inside) {
    return false;
  }
  MatK K = ldlt.solve(PHt.transpose()).transpose();
  // Near a tag pose a UWB fix corrects its bias only (a Schmidt-style partial update; the
  // Joseph form below stays right for any gain): the tag measures the pad, the fix measures
  // how far off UWB is, and a blind prediction keeps to the tag (uwb_tag_holdoff_s).
  if (biasOnly(m)) K.topRows(kBias).setZero();
  out->x = prior.x + K * innovation;
  // Joseph form keeps P symmetric positive definite.
  const MatX IKH = MatX::Identity() - K * o.H;
  out->P = IKH * prior.P * IKH.transpose() + K * o.R * K.transpose();
  if (m.kind == PositionMeasurement::kTag) updateYaw(m, out);
  return inside;
}

void TargetFilter::updateYaw(const PositionMeasurement& m, FilterState* s) const {
  if (!estimatesHeading() || !m.has_yaw) return;
  // H = e_yaw; the innovation is an angle, taken the short way round.
  const double innovation = std::remainder(m.yaw - s->x(kYaw), 2.0 * M_PI);
  const double S = s->P(kYaw, kYaw) + m.yaw_variance;
  // The first heading is not gated: the prior covers the circle. After that a heading
  // far off (a tag decoded in another orientation) is refused, the position kept.
  if (s->heading_observed && !(innovation * innovation <= kYawGateChi2 * S)) return;
  const VecX K = s->P.col(kYaw) / S;
  s->x += K * innovation;
  s->x(kYaw) = std::remainder(s->x(kYaw), 2.0 * M_PI);  // only its changes matter
  MatX IKH = MatX::Identity();
  IKH.col(kYaw) -= K;
  s->P = IKH * s->P * IKH.transpose() + (m.yaw_variance * K) * K.transpose();
  s->heading_observed = true;
}

TargetFilter::Result TargetFilter::addMeasurement(const PositionMeasurement& m,
                                                  Innovation* innovation) {
  if (innovation) {
    *innovation = Innovation();
    innovation->dof = m.kind == PositionMeasurement::kHeight ? 1 : 3;
    innovation->gate = gate(m.kind);
  }
  if (!validMeasurement(m)) return Result::kInvalid;
  const bool tag = m.kind == PositionMeasurement::kTag;
  if (tag && m.surface_radius > 0.0) surface_radius_ = m.surface_radius;
  if (!history_.empty() && m.kind != PositionMeasurement::kHeight &&
      m.stamp - lastCorrectionStamp() > config_.reset_timeout_s) {
    reset();  // a long loss: the old velocity says nothing any more
  }
  if (history_.empty()) {
    if (m.kind == PositionMeasurement::kHeight) return Result::kNoEstimate;
    return startOn(m);
  }
  const double newest = history_.back().m.stamp;
  if (m.stamp < newest - config_.history_s || m.stamp < history_.front().m.stamp) {
    return Result::kStale;
  }
  auto pos = std::upper_bound(history_.begin(), history_.end(), m.stamp,
                              [](double t, const Entry& e) { return t < e.m.stamp; });
  // Two sources may share a stamp (a lockstep simulator); one source may not.
  for (auto it = pos; it != history_.begin() && (it - 1)->m.stamp == m.stamp; --it) {
    if ((it - 1)->m.kind == m.kind) return Result::kDuplicate;
  }

  Entry entry{m, {}, false};
  const Mixture prior = propagate((pos - 1)->posterior, m.stamp);
  if (innovation) {
    const FilterState predicted = combine(prior);
    const Observation o = observation(m);
    const VecZ y = o.z - o.H * predicted.x;
    const MatS S = o.H * predicted.P * o.H.transpose() + o.R;
    const Eigen::LDLT<MatS> ldlt(S);
    innovation->nis = y.dot(ldlt.solve(y));
    innovation->compared = ldlt.info() == Eigen::Success && std::isfinite(innovation->nis);
    innovation->innovation.head(y.size()) = y;
    innovation->covariance.topLeftCorner(S.rows(), S.cols()) = S;
  }
  if (tag && !confirming_ && awaitsTagConfirmation(m.stamp)) {
    // The first tag pose on an estimate that only UWB holds (decimetres: its gate lets a
    // false detection 2 m off in) waits for a second that fits it, as a start does (see
    // confirm_window_s). Fused at once, one tag16h5 false decode made the pad "visible",
    // landing_fsm acquired it, lost it a camera period later and spent a retry; and for
    // uwb_tag_holdoff_s the fixes could not pull the estimate back (random_002 of
    // eval-random seed 11, 2026-12-24).
    if (!(has_pending_tag_ && pairFits(pending_tag_, m))) {
      if (!has_pending_tag_ || m.stamp >= pending_tag_.stamp) pending_tag_ = m;
      has_pending_tag_ = true;
      return Result::kUnconfirmed;
    }
    const PositionMeasurement first = pending_tag_;
    has_pending_tag_ = false;
    confirming_ = true;  // the pair is fused as any tag pose is
    addMeasurement(first);
    const Result r = addMeasurement(m, innovation);
    confirming_ = false;
    return r;
  }
  entry.fused = update(prior, m, &entry.posterior);
  if (tag && !confirmed() && pos == history_.end() &&
      (!entry.fused || m.stamp - history_.front().m.stamp > config_.confirm_window_s)) {
    // One detection that the next does not fit (or none soon enough to tell) was a
    // decoded texture or a mismatched board tag as likely as the pad: a tag16h5 false
    // detection 2 m off otherwise held the estimate, and a true detection 1.5 s later
    // fused into it turned the jump into a 2 m/s velocity. Start over on the newer one.
    return startOn(m);
  }
  if (tag && entry.fused) {
    candidate_count_ = 0;  // the track is confirmed: what was gated were outliers
    ++track_detections_;
  } else if (tag && pos == history_.end() && trackCandidate(m) && !uwbVouches(m.stamp)) {
    // The gated detections agree with one another, not with the estimate: the estimate,
    // not the measurements, is wrong (the pad was swapped, the vehicle relocalised).
    // Unless a UWB fix fused within reset_timeout_s says the estimate is where the pad
    // is: then they are the spoof or the wrong tag, however consistent (a pad 2 m from
    // where UWB puts it, followed, lands the vehicle beside the pad).
    reset();  // keeps candidate_ (only its count is cleared)
    history_.push_back({m, startMixture(candidate_), true});
    noteFused(history_.back());
    track_detections_ = config_.max_rejections;  // as many detections as fit candidate_
    return Result::kRestarted;
  }
  if (m.kind == PositionMeasurement::kUwb && entry.fused) uwb_fused_ = true;
  noteFused(entry);
  pos = history_.insert(pos, entry);
  // Replay every later measurement from the corrected state.
  for (auto it = pos + 1; it != history_.end(); ++it) {
    it->fused = update(propagate((it - 1)->posterior, it->m.stamp), it->m, &it->posterior);
    noteFused(*it);
  }
  prune();
  if (!entry.fused) {
    const bool off_pad = m.kind == PositionMeasurement::kHeight && !onPad(combine(prior), m);
    return off_pad ? Result::kOffPad : Result::kGated;
  }
  return biasOnly(m) ? Result::kHeldOff : Result::kFused;
}

bool TargetFilter::onPad(const FilterState& prior, const PositionMeasurement& m) const {
  if (!(surface_radius_ > 0.0)) return false;
  // Chi-square of 2 dof at 99.9 %: the pad's centre lies within sqrt(it) of the largest
  // horizontal standard deviation of where the estimate puts it.
  constexpr double kChi2TwoDof = 13.82;
  const Eigen::Matrix2d P = prior.P.block<2, 2>(kPos, kPos);
  const double largest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(P).eigenvalues().maxCoeff();
  const double from_centre = (m.position.head<2>() - prior.x.segment<2>(kPos)).norm();
  return from_centre + std::sqrt(kChi2TwoDof * std::max(largest, 0.0)) <= surface_radius_;
}

bool TargetFilter::biasOnly(const PositionMeasurement& m) const {
  return m.kind == PositionMeasurement::kUwb &&
         m.stamp - lastFused(PositionMeasurement::kTag) < config_.uwb_tag_holdoff_s;
}

bool TargetFilter::awaitsTagConfirmation(double t) const {
  return config_.confirm_window_s > 0.0 &&
         t - lastFused(PositionMeasurement::kTag) > config_.reset_timeout_s;
}

bool TargetFilter::pairFits(const PositionMeasurement& a, const PositionMeasurement& b) const {
  const PositionMeasurement& first = a.stamp <= b.stamp ? a : b;
  const PositionMeasurement& second = a.stamp <= b.stamp ? b : a;
  const double dt = second.stamp - first.stamp;
  if (!(dt > 0.0 && dt <= config_.confirm_window_s)) return false;
  FilterState fitted;
  return update(propagate(start(first), second.stamp), second, &fitted);
}

bool TargetFilter::uwbVouches(double t) const {
  return t - last_uwb_agreement_ <= config_.reset_timeout_s;
}

TargetFilter::Result TargetFilter::startOn(const PositionMeasurement& m) {
  reset();
  history_.push_back({m, startMixture(start(m)), true});
  noteFused(history_.back());
  const bool tag = m.kind == PositionMeasurement::kTag;
  track_detections_ = tag ? 1 : 0;
  uwb_fused_ = !tag;
  return Result::kStarted;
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
  *out = combine(propagate(history_.back().posterior, std::max(t, history_.back().m.stamp)));
  return true;
}

Eigen::Vector3d TargetFilter::padVelocity(const FilterState& s) const {
  return s.x.segment<3>(kVel) + velocityAt(s.stamp);
}

Eigen::Vector3d TargetFilter::padAcceleration(const FilterState& s) const {
  Eigen::Vector3d a = s.x.segment<3>(kAcc);
  if (estimatesHeading()) {
    const Eigen::Vector3d u = padVelocity(s);
    a += s.x(kYawRate) * Eigen::Vector3d(-u.y(), u.x(), 0.0);  // yaw_rate z x u
  }
  return a;
}

bool TargetFilter::expire(double now) {
  if (history_.empty() || now - lastCorrectionStamp() <= config_.reset_timeout_s) return false;
  reset();
  return true;
}

}  // namespace pad_estimator
