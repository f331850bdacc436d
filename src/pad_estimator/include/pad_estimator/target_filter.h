// Kalman filter of the pad relative to the vehicle (paper eq. 11-19), extended with
// height, the pad's acceleration and the pad's heading: state
// X = [x y z vx vy vz ax ay az yaw yaw_rate] (pad minus vehicle, m and m/s; the pad's own
// acceleration, m/s^2; the pad's heading in the level frame and its rate, rad and rad/s)
// in the level frame (vehicle-centred, ENU axes; yaw does not rotate it). The vehicle's
// own velocity change is the control input (eq. 13). The pad's acceleration is a Singer
// process (first-order Gauss-Markov: steady-state std pad_accel_std, correlation time
// pad_accel_tau_s); with pad_accel_std = 0 it stays zero and the filter is the paper's
// constant-velocity one. Predicting a 0.37 s old detection to the present with
// constant velocity misses 1/2 a L^2 of a turning pad (3 cm at 1.5 m/s on a 10 m circle).
//
// Turning pads (pad_yaw_rate_std > 0): a pad rides on a vehicle, and a vehicle's velocity
// turns with its heading (a car, a boat, a cart: constant velocity in its own frame).
// The tag gives the heading; its rate turns the pad's horizontal velocity, so the
// acceleration of a pad on a curve, yaw_rate x velocity, is known as soon as the turn
// is, instead of being learnt by the Singer state over its correlation time (on a
// circle that lags by tens of degrees). The Singer state keeps what the turn does not
// explain (braking, a sideways sway). The yaw rate is a Gauss-Markov process (std
// pad_yaw_rate_std, correlation time pad_yaw_rate_tau_s); the model is nonlinear in it,
// so the filter is an extended one (its Jacobian in propagate()).
//
// Steady and manoeuvring pads (maneuver_switch_s > 0): one Singer noise cannot suit both.
// Large enough to follow a sway, it lets the acceleration state wander by a few cm/s^2 on a
// pad that drives straight or stands, and a descent flown blind for the last second or two
// extrapolates that wander by 1/2 a t^2 (random_055 of seed 1: 16 cm). So two models run
// side by side as an interacting multiple model filter (IMM; Blom and Bar-Shalom 1988): the
// configured one, and a steady one in which the pad does not accelerate except by turning
// (no Singer acceleration, and a smaller white acceleration: steady_accel_noise). Each
// detection weighs them by how well each predicted it; the
// estimate is their mixture, and the pad switches model with a mean sojourn time of
// maneuver_switch_s.
//
// Swaying pads (sway_models > 0, with the IMM): a pad that sways (a ship's roll, a cart
// weaving, random_056 of eval-random seed 1: 1.14 m every 5.86 s) accelerates as a
// sinusoid. The Singer state follows it only with a lag (it assumes the acceleration
// decays, where a sway's turns round), and over the detections' latency the lag grows
// into the predicted position (the sway stream of tag_servo_bench: 8 cm behind at 0.41 s).
// A filter tracks a sinusoid without lag only when its model holds the sinusoid (the
// internal model principle), so each sway model makes the acceleration a lightly damped
// oscillator, a'' + 2 zeta w a' + w^2 a = noise, with its jerk a' a state: a narrowband
// process of std sway_accel_std around the period 2 pi / w. The period is not known: the
// models form a bank of periods spaced geometrically over [sway_period_min_s,
// sway_period_max_s], and the IMM weighs them as it weighs the steady and Singer ones.
// Their white acceleration is the steady model's (steady_accel_noise): the oscillator holds
// the sway, and a looser model loses to the steady one wherever the sway's acceleration
// passes through zero, where both predict alike.
//
// Measurements arrive late and possibly out of order: each is fused at its capture time and the
// later ones are replayed (the history is short), so the state predicted to the
// present is what a zero-latency filter would give.
//
// Three kinds of measurement, each with its own gate (PositionMeasurement::Kind):
//  - tag poses: the relative position (and the pad's heading); they alone weigh the models,
//    start, confirm and restart the estimate, and make it "seen";
//  - UWB relative fixes (the pad's fix minus the vehicle's): the relative position plus a
//    bias, a state (kBias). A fix is off by what the anchors' geometry and multipath make of
//    the ranges, a few decimetres that change over tens of seconds, not by white noise; with
//    the bias a state, the tag poses measure it and a blind prediction keeps the pad where
//    the tag put it, instead of being pulled by the bias towards the fix (uwb_bias_std,
//    uwb_bias_tau_s). Without a tag the fixes alone give an estimate (UWB guidance);
//  - heights over the pad (a rangefinder): the relative z only. A reading off the estimate
//    by more than its gate (the ground beside a raised pad) is not fused.
#pragma once

#include <Eigen/Core>
#include <array>
#include <deque>
#include <limits>
#include <string>
#include <vector>

namespace pad_estimator {

struct FilterConfig {
  double accel_noise = 0.1;           // m/s^2/sqrt(Hz): white-acceleration density of the pad
  double pad_accel_std = 0.0;         // m/s^2, steady-state std of the pad's acceleration
  double pad_accel_tau_s = 2.0;       // s, correlation time of the pad's acceleration
  double pad_yaw_rate_std = 0.0;      // rad/s, steady-state std of the pad's yaw rate; 0 = the
                                      // heading is not estimated (measured headings ignored)
  double pad_yaw_rate_tau_s = 5.0;    // s, correlation time of the pad's yaw rate
  double maneuver_switch_s = 0.0;     // s, mean time the pad keeps to steady or manoeuvring
                                      // motion; 0 = one model (the configured one), > 0 = IMM
                                      // with a steady model beside it (needs pad_accel_std > 0)
  double steady_accel_noise = 0.01;   // m/s^2/sqrt(Hz), the steady and sway models' white-
                                      // acceleration density, <= accel_noise: a steady model as
                                      // free as the manoeuvring one would follow a mild sway as
                                      // well, so neither would win and its acceleration would be
                                      // diluted; sway models as free lose to the steady one at
                                      // each zero crossing of the sway's acceleration
  int sway_models = 0;                // sway models in the IMM (a bank of periods); 0 = none.
                                      // > 0 needs maneuver_switch_s > 0
  double sway_period_min_s = 4.0;     // s, shortest period of the bank
  double sway_period_max_s = 20.0;    // s, longest (unused with one model)
  double sway_accel_std = 0.5;        // m/s^2, steady-state std of a sway's acceleration
  double sway_damping = 0.05;         // damping ratio zeta of the sway oscillator, in (0, 1):
                                      // its amplitude and phase wander over 1 / (zeta w)
  double initial_velocity_std = 1.0;  // m/s, relative velocity uncertainty at (re)start
  double gate_chi2 = 16.27;           // Mahalanobis gate on the 3-D innovation (99.9 %)
  int max_rejections = 4;             // consecutive gated measurements, consistent with one
                                      // another, that restart the filter on them
  double history_s = 1.5;             // s: oldest capture time still fused (max latency)
  double reset_timeout_s = 2.0;       // s without a fused detection: forget the estimate
  // s: a track started on one detection is confirmed by a second that fits it within
  // this; a start that the next detection does not fit, or none within it, was a false
  // detection (or is too old to say) and the track starts over on the newer one.
  // 0 = no confirmation: every start is an estimate at once.
  double confirm_window_s = 0.5;
  // m/s per axis, the noise of each vehicle velocity sample (the autopilot's estimate;
  // SITL's is 0.02 m/s). The displacement integrated from the samples carries it into the
  // predicted relative position; 0 = the velocity is exact.
  double vehicle_velocity_std = 0.02;
  // The UWB relative fix's bias (see above): its std per axis at the start (m), and the
  // time (s) over which its variance grows by twice that (a random walk: a bias changes as
  // the geometry does, slowly). 0 = the fixes are unbiased (their covariance is all).
  double uwb_bias_std = 0.5;
  double uwb_bias_tau_s = 30.0;
  double uwb_gate_chi2 = 16.27;  // gate on the UWB fix's 3-dof innovation (99.9 %)
  // s: a UWB fix this soon after the last fused tag pose corrects only its bias (kHeldOff):
  // the pad is the tag's. Blind for a second or two after a tag pose (the final descent
  // below the height at which the board fits the image), the prediction from millimetre
  // poses is better than decimetre fixes near the ground, which the models' conservative
  // spread would otherwise let pull it (narrow_camera_sway, 2026-12-24: 10 cm at the
  // contact). 0 = always fused in full.
  double uwb_tag_holdoff_s = 3.0;
  double height_gate_chi2 = 10.83;  // gate on a height's 1-dof innovation (99.9 %)
  std::string invalidReason() const;
  // Period of sway model k in [0, sway_models), s.
  double swayPeriod(int k) const;
};

struct PositionMeasurement {
  // kTag: a tag pose; kUwb: a UWB relative fix (its bias not removed); kHeight: a range,
  // position = the point the beam met, relative to the vehicle (x, y: the tilt's offset;
  // z: minus the height over that surface), covariance(2, 2) the variance of z (the other
  // entries unused). It measures the pad's z only where the beam is sure to meet the pad.
  enum Kind { kTag, kUwb, kHeight };
  Kind kind = kTag;
  double stamp = 0.0;                                    // capture time, s
  Eigen::Vector3d position = Eigen::Vector3d::Zero();    // pad minus vehicle, level frame, m
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // m^2
  // kTag: m, radius of the level top around the pad's centre (the circle inscribed in the
  // pad, or in its tags' outline): a beam meeting the surface inside it met the pad.
  // 0 = not known (no range is then taken for the pad's height).
  double surface_radius = 0.0;
  // The pad's heading (its x axis in the level frame, rad), when the pose gives it.
  bool has_yaw = false;
  double yaw = 0.0;
  double yaw_variance = 0.0;  // rad^2
};

// Indices into FilterState::x.
// kJerk: the pad's jerk, a state of the sway models only (zero and fixed in the others).
// kBias: the UWB relative fix's bias (zero and fixed with uwb_bias_std 0).
enum StateIndex {
  kPos = 0,
  kVel = 3,
  kAcc = 6,
  kYaw = 9,
  kYawRate = 10,
  kJerk = 11,
  kBias = 14,
  kStates = 17
};

struct FilterState {
  double stamp = 0.0;
  // position, relative velocity, pad acceleration, pad heading (unwrapped), yaw rate, jerk
  Eigen::Matrix<double, kStates, 1> x = Eigen::Matrix<double, kStates, 1>::Zero();
  Eigen::Matrix<double, kStates, kStates> P = Eigen::Matrix<double, kStates, kStates>::Zero();
  bool heading_observed = false;  // a heading was fused: yaw and yaw_rate are estimates
  // Probability that the pad manoeuvres (any model but the steady one): 1 with one model.
  double maneuver_probability = 1.0;
  // Probability that it sways (the sway models together), and the period of the likeliest
  // sway model (s; 0 without sway models).
  double sway_probability = 0.0;
  double sway_period_s = 0.0;
};

// A measurement against the estimate predicted to its stamp (the models' mixture), as
// pad_estimator/innovations publishes it. For a consistent filter, nis is chi-square with
// dof degrees of freedom (mean dof).
struct Innovation {
  bool compared = false;  // false: no estimate to compare with (a start), or refused before
  int dof = 3;            // measured components: 3 (tag, UWB), 1 (height)
  Eigen::Vector3d innovation = Eigen::Vector3d::Zero();  // m, measured minus predicted
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // m^2, S = H P H' + R
  double nis = 0.0;                                      // innovation' S^-1 innovation
  double gate = 0.0;                                     // the kind's gate on nis
};

class TargetFilter {
 public:
  // kNoEstimate: a height, with no estimate to correct. kHeldOff: a UWB fix within
  // uwb_tag_holdoff_s of a fused tag pose, fused into its bias only. kOffPad: a range whose
  // beam is not sure to meet the pad (see onPad()): it measured some other surface.
  // kUnconfirmed: a tag pose on an estimate with no tag pose fused within reset_timeout_s
  // (UWB's), held until a second one fits it within confirm_window_s; then both are fused
  // (the first is not reported again).
  enum class Result {
    kFused,
    kStarted,
    kRestarted,
    kGated,
    kStale,
    kDuplicate,
    kInvalid,
    kNoEstimate,
    kHeldOff,
    kOffPad,
    kUnconfirmed
  };
  static constexpr int kResults = 11;
  static const char* name(Result r);  // a sentence for the log
  static const char* key(Result r);   // one word: EstimatorInnovation.result

  explicit TargetFilter(const FilterConfig& config);

  // Vehicle velocity (level frame = ENU, m/s) at `stamp`; samples are kept in stamp
  // order whatever order they arrive in (duplicate stamps, non-finite values and any
  // component above 1000 m/s are ignored). Between samples it is linear, beyond the
  // last one it is held.
  void addVehicleVelocity(double stamp, const Eigen::Vector3d& v);
  // Stamp of the newest vehicle velocity sample; -inf when none.
  double newestVehicleVelocity() const;
  // True when samples bracket t no more than max_gap_s apart (or one is at t): the
  // velocity at t is interpolated, not held.
  bool hasVehicleVelocityAt(double t, double max_gap_s) const;
  // Forgets the vehicle velocity samples (the clock went back).
  void clearVehicleVelocity() { velocity_.clear(); }

  // kInvalid for a non-finite value, a position beyond 1e6 m, a covariance entry beyond
  // 1e12 m^2, a covariance that is not symmetric positive definite, or a heading (when
  // has_yaw) that is not finite or has a variance outside (0, 1e6]. The heading is fused
  // after the position (its own 1-dof gate), only when the position was. With
  // `innovation`, the measurement against the estimate is returned there.
  Result addMeasurement(const PositionMeasurement& m, Innovation* innovation = nullptr);
  double gate(PositionMeasurement::Kind kind) const;

  // State predicted to time t (>= the last fused capture); false if no estimate.
  bool predict(double t, FilterState* out) const;
  // The pad's own velocity in `s` (level frame): its relative velocity plus the vehicle
  // velocity this filter used at s.stamp. The relative velocity follows every velocity
  // sample (eq. 13), noise included; only the same sample takes that noise out again.
  Eigen::Vector3d padVelocity(const FilterState& s) const;
  // The pad's own acceleration in `s` (level frame): the Singer state plus the turn,
  // yaw_rate x the pad's horizontal velocity.
  Eigen::Vector3d padAcceleration(const FilterState& s) const;

  // Drops the estimate when the last fused tag pose or UWB fix is older than reset_timeout_s.
  // Returns true when it did.
  bool expire(double now);
  void reset();

  bool initialised() const { return !history_.empty(); }
  // Two detections that fit one motion are behind the estimate (see confirm_window_s):
  // before that, one detection says where a tag was decoded, not that it is the pad.
  // A UWB fix vouches for an estimate as a second detection does (it is no false decode).
  bool confirmed() const {
    return !history_.empty() &&
           (config_.confirm_window_s == 0.0 || track_detections_ >= 2 || uwb_fused_);
  }
  // The pad's acceleration is estimated (the Singer state or the turn), not held at zero.
  bool estimatesAcceleration() const { return config_.pad_accel_std > 0.0 || estimatesHeading(); }
  // The pad's heading and yaw rate are states (pad_yaw_rate_std > 0).
  bool estimatesHeading() const { return config_.pad_yaw_rate_std > 0.0; }
  // Two models (steady and manoeuvring), and the sway models, are mixed
  // (maneuver_switch_s > 0).
  bool mixesModels() const { return config_.maneuver_switch_s > 0.0; }

  // Capture stamp of the newest fused tag pose; -inf when none.
  double lastFusedStamp() const;
  // Stamp of the newest fused tag pose or UWB fix (what keeps the estimate horizontally);
  // -inf when none.
  double lastCorrectionStamp() const;
  // Stamp of the newest fused measurement of `kind`; -inf when none.
  double lastFused(PositionMeasurement::Kind kind) const;
  // Stamp of the newest UWB fix that agreed with the estimate (fused, or held off within its
  // gate): UWB is alive and vouches for the estimate. -inf when none.
  double lastUwbAgreement() const { return last_uwb_agreement_; }

 private:
  // The models, in the order of Mixture::model: the pad keeps its velocity (turning with
  // its yaw rate), it also accelerates (the Singer state), or it sways (kFirstSway + k, the
  // sway bank's period k).
  enum Model { kSteady = 0, kManeuvering = 1, kFirstSway = 2 };
  // Each model's estimate and its probability. With one model only kManeuvering is used,
  // at probability 1.
  struct Mixture {
    std::vector<FilterState> model;
    std::vector<double> probability;
  };
  int models() const { return mixesModels() ? kFirstSway + config_.sway_models : kFirstSway; }
  struct Entry {
    PositionMeasurement m;
    Mixture posterior;  // after this measurement (or the prediction if it was gated)
    bool fused = false;
  };
  FilterState start(const PositionMeasurement& m) const;  // on a tag pose or a UWB fix
  Mixture startMixture(const FilterState& s) const;
  FilterState propagate(const FilterState& s, double t, int model = kManeuvering) const;
  // The IMM's interaction and prediction: each model starts the step from its own mix of
  // the models' estimates (weighted by the chance that the pad switched) and is predicted
  // to t; the probabilities become the predicted ones.
  Mixture propagate(const Mixture& s, double t) const;
  // The mixture as one estimate (its mean and covariance, spread included).
  FilterState combine(const Mixture& s) const;
  // Returns true if the measurement was fused, false if gated (a tag's heading is fused or
  // gated on its own after its position). With `log_likelihood`: the innovation's Gaussian
  // log-likelihood is returned there, and the update is made whatever the gate says (the
  // mixture gates).
  bool update(const FilterState& prior, const PositionMeasurement& m, FilterState* out,
              double* log_likelihood = nullptr) const;
  // Every model updated, and reweighted on a tag pose; false (and the prediction kept) when
  // every model gates the measurement.
  bool update(const Mixture& prior, const PositionMeasurement& m, Mixture* out) const;
  void updateYaw(const PositionMeasurement& m, FilterState* s) const;
  Eigen::Vector3d velocityAt(double t) const;
  Eigen::Vector3d displacement(double t0, double t1) const;  // of the vehicle, integral of v
  // s, the mean interval of the kept vehicle velocity samples; +inf with one, 0 with none
  // (no sample: the vehicle is taken as still, exactly).
  double velocitySampleInterval() const;
  // A UWB fix within uwb_tag_holdoff_s after the newest fused tag pose: it corrects its bias
  // only.
  bool biasOnly(const PositionMeasurement& m) const;
  // A range's beam met the pad: the point it met lies inside the pad's surface_radius with
  // the estimate's horizontal uncertainty (its largest axis, at 99.9 %) to spare. Before a
  // tag pose gave the radius, or while the estimate is only UWB's (decimetres), no beam
  // is: the ground beside a raised pad read as its height locked the pad's z 0.6 m low and
  // gated the first tag poses (random_002 of eval-random seed 11, 2026-12-24).
  bool onPad(const FilterState& prior, const PositionMeasurement& m) const;
  // No tag pose fused within reset_timeout_s of t (none, or the estimate is UWB's alone): a
  // tag pose at t waits for a second (confirm_window_s > 0).
  bool awaitsTagConfirmation(double t) const;
  // Two tag poses within confirm_window_s of each other that one motion explains (the later
  // within gate_chi2 of a start on the earlier).
  bool pairFits(const PositionMeasurement& a, const PositionMeasurement& b) const;
  // A UWB fix fused within reset_timeout_s of t: the estimate is where UWB puts the pad.
  bool uwbVouches(double t) const;
  // A new estimate on `m` alone (a tag pose: unconfirmed); the old one (if any) is dropped.
  Result startOn(const PositionMeasurement& m);
  // Fuses a gated detection (the newest) into the restart hypothesis; true when
  // max_rejections consecutive gated detections fit it.
  bool trackCandidate(const PositionMeasurement& m);
  void prune();

  FilterConfig config_;
  Eigen::MatrixXd switch_rates_;  // generator of the model switches (per s; see the constructor)
  std::deque<Entry> history_;     // sorted by capture time
  std::deque<std::pair<double, Eigen::Vector3d>> velocity_;
  FilterState candidate_;     // restart hypothesis built from the gated detections
  int candidate_count_ = 0;   // consecutive gated detections that fit it (0: none)
  int track_detections_ = 0;  // tag poses fused since it (re)started (see confirmed())
  bool uwb_fused_ = false;    // a UWB fix was fused since it (re)started
  // Newest fused stamp of each kind since it (re)started (pruning keeps them).
  std::array<double, 3> last_fused_{};
  double last_uwb_agreement_ = -std::numeric_limits<double>::infinity();
  // The newest tag pose's surface_radius (m, 0 = none yet): a property of the pad, kept
  // through resets.
  double surface_radius_ = 0.0;
  // The tag pose awaiting its confirmation (awaitsTagConfirmation), and whether the pair
  // is being fused (it then goes the usual way).
  PositionMeasurement pending_tag_;
  bool has_pending_tag_ = false;
  bool confirming_ = false;
  void noteFused(const Entry& e);
};

}  // namespace pad_estimator
