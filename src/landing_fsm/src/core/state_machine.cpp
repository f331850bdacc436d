#include "landing_fsm/state_machine.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace landing_fsm {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Longest control step integrated at once: a stalled caller must not make the
// slew limiter or the PID jump.
constexpr double kMaxDt = 0.2;
// The largest pad acceleration fed forward (the estimator's, m/s^2): a diverging estimate
// must not become a command.
constexpr double kMaxPadAcceleration = 3.0;

// Derived thresholds (docs/architecture.md, "Derived thresholds"). Detections thin out
// well before the decode limit (blur, noise, tilt shrink the tag): search at 80 % of it.
constexpr double kDetectMargin = 0.8;
// The search height keeps the tag's outline 1.5x inside the image and the pad within
// the footprint for a UWB relative error up to this (two fixes of ~0.3 m each, NLOS).
constexpr double kSearchFitMargin = 1.5;
constexpr double kSearchUwbErrorM = 1.0;
// Tracking height: the outline 1.3x inside the image with the vehicle off by the
// track tolerance, so that tracking never loses the tag by its own offset.
constexpr double kHoverFitMargin = 1.3;
// The alignment tolerance is never tighter than this many sigmas of the estimate.
constexpr double kAlignSigmas = 3.0;
// The closing speed assumed in the align timeout is never below this.
constexpr double kMinClosingSpeed = 0.2;
// TOUCHDOWN waits for alignment at most this many response times (lead = tau + dead
// time): a first-order vehicle removes 95 % of an offset in 3 tau; one that has not by
// then cannot (a pad curving faster than it follows), and the contact decides instead.
constexpr double kTouchdownWaitResponses = 3.0;
// The derivative gain kept for damping is at most this: the D term feeds the vehicle's
// velocity back through its lag and dead time, a loop of gain kd that is stable for any
// such response while kd < 1 (small gain); 0.8 keeps a margin of 1.25.
constexpr double kMaxDerivedKd = 0.8;

bool fresh(bool received, double stamp, double now, double timeout) {
  return received && now - stamp <= timeout;
}

Eigen::Matrix2d yawRotation(double yaw) { return Eigen::Rotation2Dd(yaw).toRotationMatrix(); }

// Whether `condition` has held for at least `duration` s; *since is when it began to
// hold (-1 while it does not).
bool heldFor(bool condition, double now, double duration, double* since) {
  if (!condition) {
    *since = -1.0;
    return false;
  }
  if (*since < 0.0) *since = now;
  return now - *since >= duration;
}

}  // namespace

const char* stateName(State state) {
  switch (state) {
    case State::kIdle:
      return "IDLE";
    case State::kUwbGuidance:
      return "UWB_GUIDANCE";
    case State::kTracking:
      return "TRACKING";
    case State::kDescending:
      return "DESCENDING";
    case State::kTouchdown:
      return "TOUCHDOWN";
    case State::kDone:
      return "DONE";
    case State::kHold:
      return "HOLD";
    case State::kFollow:
      return "FOLLOW";
  }
  return "UNKNOWN";
}

namespace {
// The states the tracking law flies, on the pad's vision estimate.
bool tracksPad(State state) {
  return state == State::kTracking || state == State::kDescending || state == State::kTouchdown;
}
}  // namespace

bool isActive(State state) {
  return state == State::kUwbGuidance || state == State::kTracking || state == State::kDescending ||
         state == State::kTouchdown || state == State::kFollow;
}

LandingStateMachine::LandingStateMachine(const Params& params) : guidance_(params) {
  setParams(params);
}

void LandingStateMachine::setParams(const Params& params) {
  params_ = params;
  guidance_.setParams(params_);
  limiter_.setParams(params_);
  disturbance_.setConfig({params_.disturbance_observer_tau_s, params_.disturbance_limit,
                          params_.disturbance_accel_tau_s, params_.disturbance_accel_crossover_s});
}

bool LandingStateMachine::start(double now, std::string* why) {
  // A second start while landing changes nothing (no reset of the retries or of the
  // handshake): refused, the landing in progress goes on.
  // FOLLOW (retries spent, following the pad) accepts a new attempt: the operator
  // decides when to try again.
  if (isActive(state_) && state_ != State::kFollow) {
    if (why) *why = std::string("already landing (") + stateName(state_) + ")";
    return false;
  }
  // DONE: landed and disarmed on the pad. A stray start must not re-arm and lift a
  // vehicle that may already be in someone's hands; a new landing needs a new
  // landing_fsm (restart the nodelet).
  if (state_ == State::kDone) {
    if (why) *why = "landed and disarmed (DONE): restart landing_fsm for a new landing";
    return false;
  }
  retries_ = 0;
  confirmed_ = false;
  disarm_requested_ = false;
  land_requested_ = false;
  last_offboard_request_ = last_arm_request_ = last_disarm_request_ = last_land_request_ = -1e9;
  transition(State::kUwbGuidance, "start", now);
  if (why) *why = "landing started";
  return true;
}

bool LandingStateMachine::abort(double now, std::string* why) {
  if (!isActive(state_)) {
    if (why) *why = std::string("nothing to abort (") + stateName(state_) + ")";
    return false;
  }
  transition(State::kHold, "abort", now);
  if (why) *why = "landing aborted, holding";
  return true;
}

void LandingStateMachine::transition(State next, const std::string& reason, double now) {
  if (next == State::kTracking && state_ != State::kDescending) {
    guidance_.reset();
    track_height_ = derived_.hover_height;
  }
  // One attempt (TRACKING entered from guidance) has one alignment budget and one
  // descent budget, spent over every TRACKING <-> DESCENDING cycle: a chattering pair
  // (aligned, then the tighter descent tolerance lost) must end too.
  if (next == State::kTracking && state_ != State::kDescending) {
    align_budget_ = -1.0;  // set on the first TRACKING tick
    align_spent_ = descent_spent_ = 0.0;
  }
  if (next == State::kTouchdown) {
    landed_since_ = -1.0;
    pushing_since_ = -1.0;
    touchdown_waited_ = 0.0;
    disarm_requested_ = false;
    touchdown_entry_height_ = last_height_;
  }
  dwell_since_ = -1.0;
  acquire_since_ = -1.0;
  exit_since_ = -1.0;
  uwb_hovering_ = false;
  stale_hovering_ = false;
  state_ = next;
  reason_ = reason;
  state_since_ = now;
  transitioned_ = true;
}

void LandingStateMachine::fallBack(const std::string& reason, double now) {
  ++retries_;
  if (static_cast<long>(retries_) > params_.max_retries) {
    const std::string spent = "retries_spent after " + reason;
    switch (params_.retries_spent_action) {
      case RetriesSpentAction::kFollow:
        transition(State::kFollow, spent + ": following the pad on UWB", now);
        break;
      case RetriesSpentAction::kHold:
        transition(State::kHold, spent, now);
        break;
      case RetriesSpentAction::kLand:
        transition(State::kHold, spent + ": landing in place (" + params_.land_mode + ")", now);
        land_requested_ = true;
        break;
    }
  } else {
    transition(State::kUwbGuidance, reason, now);
  }
}

LandingStateMachine::Freshness LandingStateMachine::freshness(const Inputs& in) const {
  Freshness f;
  const double now = in.now;
  f.autopilot = fresh(in.autopilot.received, in.autopilot.stamp, now, params_.state_timeout_s);
  f.pose = fresh(in.pose.received, in.pose.stamp, now, params_.pose_timeout_s);
  f.velocity = fresh(in.velocity.received, in.velocity.stamp, now, params_.velocity_timeout_s);
  // The IMU comes faster than the velocity; its age is bounded as the velocity's is.
  f.acceleration =
      fresh(in.acceleration.received, in.acceleration.stamp, now, params_.velocity_timeout_s);
  const TargetInput& t = in.target;
  f.estimate = fresh(t.received, t.stamp, now, params_.target_timeout_s) && t.valid &&
               t.position.allFinite();
  f.target = f.estimate && t.visible &&
             t.detection_age + std::max(0.0, now - t.stamp) <= params_.target_max_age_s;
  f.uwb = f.estimate && t.uwb_age + std::max(0.0, now - t.stamp) <= params_.uwb_timeout_s;
  f.target_seen = f.target && detections_.seen(now, params_.target_timeout_s);
  return f;
}

Eigen::Vector2d LandingStateMachine::padAcceleration(const Inputs& in) const {
  if (!in.target.acceleration_estimated) return Eigen::Vector2d::Zero();
  Eigen::Vector2d a = in.target.acceleration;
  if (!a.allFinite()) return Eigen::Vector2d::Zero();
  if (a.norm() > kMaxPadAcceleration) a *= kMaxPadAcceleration / a.norm();
  return a;
}

double LandingStateMachine::estimateHeight(const Inputs& in, const Freshness& f) const {
  // pad_estimator's: the rangefinder, the tag, UWB and the vehicle's climb in one filter.
  return f.estimate && in.target.height_valid ? in.target.height : kNaN;
}

bool LandingStateMachine::leftThePad(const Inputs& in, const Freshness& f) const {
  // The surface under the rangefinder farther than the estimate's pad (its range's
  // innovation, the vehicle's own climb in the prediction): the ground past the edge of a
  // raised pad. NaN (no recent range) is not a drop.
  return params_.pad_edge_drop > 0.0 && f.estimate &&
         in.target.surface_drop > params_.pad_edge_drop;
}

bool LandingStateMachine::padRelative(const Inputs& in, const Freshness& f,
                                      Eigen::Vector2d* relative) const {
  // The estimator predicted it to its stamp, blind or not (its prediction integrates the
  // vehicle's velocity and the pad's modelled motion); nothing is added here.
  if (!f.estimate) return false;
  *relative = in.target.position.head<2>();
  return true;
}

bool LandingStateMachine::requestDue(double* last_request, double now) const {
  if (now - *last_request < params_.request_retry_s) return false;
  *last_request = now;
  return true;
}

bool LandingStateMachine::checkAutopilot(const Inputs& in, const Freshness& f, double height,
                                         Output* out) {
  const double now = in.now;
  if (!f.autopilot || !in.autopilot.connected) {
    transition(State::kHold, "autopilot_lost", now);
    return false;
  }
  const bool offboard = in.autopilot.mode == params_.offboard_mode;
  const bool armed = in.autopilot.armed;
  if (!confirmed_ && offboard && armed) confirmed_ = true;
  if (!confirmed_) {
    if (now - state_since_ > params_.handshake_timeout_s) {
      transition(State::kHold, offboard ? "arming_timeout" : "offboard_timeout", now);
      return false;
    }
    // Stream first: the autopilot rejects OFFBOARD without a setpoint stream.
    if (now - first_tick_ >= params_.stream_before_request_s) {
      if (!offboard) out->request_offboard = requestDue(&last_offboard_request_, now);
      if (!armed && params_.arm_on_start) out->request_arm = requestDue(&last_arm_request_, now);
    }
    return false;
  }
  if (!offboard) {
    // Someone else (the pilot, the autopilot's own failsafe) changed the mode:
    // hand over and never switch back on our own.
    transition(State::kHold, "offboard_lost", now);
    return false;
  }
  if (!armed) {
    const bool low = state_ == State::kTouchdown ||
                     (state_ == State::kDescending && height < params_.touch_height);
    if (disarm_requested_) {
      transition(State::kDone, "disarmed", now);
    } else if (low) {
      transition(State::kDone, "disarmed_by_autopilot", now);
    } else {
      transition(State::kHold, "disarmed_externally", now);
    }
    return false;
  }
  // Stale local pose / velocity (a telemetry hiccup, a node behind for a moment):
  // stop in place (zero velocity; the autopilot holds) for stale_grace_s, then HOLD.
  const char* stale = !f.pose ? "pose_stale" : !f.velocity ? "velocity_stale" : nullptr;
  if (stale) {
    const bool pose_stale = !f.pose;
    const bool received = pose_stale ? in.pose.received : in.velocity.received;
    const double stamp = pose_stale ? in.pose.stamp : in.velocity.stamp;
    const double timeout = pose_stale ? params_.pose_timeout_s : params_.velocity_timeout_s;
    if (beyondGrace(received, stamp, timeout, now)) {
      transition(State::kHold, stale, now);
    } else {
      reason_ = std::string(stale) + ", hovering";
      stale_hovering_ = true;
    }
    return false;
  }
  if (stale_hovering_) {
    stale_hovering_ = false;
    reason_ = "telemetry_resumed";
  }
  return true;
}

bool LandingStateMachine::beyondGrace(bool received, double stamp, double timeout,
                                      double now) const {
  // An input never received since the start is awaited (hovering) as long as the
  // OFFBOARD handshake: a subscriber connecting late under load is not a failure.
  if (!received) return now - state_since_ > params_.handshake_timeout_s;
  return now - stamp > timeout + params_.stale_grace_s;
}

double LandingStateMachine::descentTolerance(double height) const {
  const double h = std::isfinite(height) ? std::max(height, 0.0) : 0.0;
  return std::min(params_.descent_tolerance_min + params_.descent_tolerance_per_m * h,
                  derived_.align_tolerance);
}

void LandingStateMachine::derive(const Inputs& in) {
  Derived d;
  // The lead: the vehicle answers a velocity setpoint after its dead time and with its
  // lag tau, so the velocity fed forward is the pad's tau + dead_time ahead.
  const VelocityResponseEstimate& r = response_.estimate();
  d.response_identified = params_.identify_response && r.valid;
  d.vehicle_tau = r.valid ? r.tau : 0.0;
  d.vehicle_dead_time = r.valid ? r.dead_time : 0.0;
  d.lead_s =
      d.response_identified ? std::min(r.tau + r.dead_time, 2.0) : params_.accel_feedforward_s;
  // Stiffness and damping. With the pad's velocity and acceleration fed forward, the
  // horizontal error of a vehicle of lag T (tau + dead time) under u = kp e + kd de/dt
  // obeys T s^2 + (1 + kd) s + kp = 0: damping (1 + kd) / (2 sqrt(kp T)). What the feed-
  // forward misses of the pad's acceleration, a (the filter's estimate of a sway's trails
  // it, and collapses for a moment at each of its zero crossings), the vehicle follows
  // T a late: an offset T a / kp, the tail of eval-random (random_034 and random_100 of
  // seed 1: 8-10 cm off a swaying pad, the tag in view and the error known). So kp is the
  // stiffest the damping allows with kd at its bound, (1 + kd_max)^2 / (4 zeta^2 T), never
  // below kp_xy and at most kMaxDerivedPGain (the vision delay's well-damped gain); kd then
  // rises to keep the damping. kp_xy 1.2 at tau 1 s alone leaves a damping of 0.48 (a
  // fifth of an offset overshot, ringing for 5-7 s; random_066 of seed 1 swung +-9 cm
  // over a static pad).
  d.kp_xy = params_.pid_xy.kp;
  d.kd_xy = params_.pid_xy.kd;
  if (d.response_identified && params_.tracking_damping > 0.0) {
    const double zeta = params_.tracking_damping;
    const double stiffest =
        std::pow(1.0 + kMaxDerivedKd, 2) / (4.0 * zeta * zeta * std::max(d.lead_s, 1e-3));
    d.kp_xy =
        std::clamp(stiffest, params_.pid_xy.kp, std::max(params_.pid_xy.kp, kMaxDerivedPGain));
    const double needed = 2.0 * zeta * std::sqrt(d.kp_xy * d.lead_s) - 1.0;
    d.kd_xy = std::max(params_.pid_xy.kd, std::min(needed, kMaxDerivedKd));
  }

  // Alignment: never demand more than the estimate can tell (kAlignSigmas sigmas), and
  // never accept more than a touchdown would (touchdown_max_error retries).
  const double sigma = in.target.position_std;
  d.align_tolerance = params_.track_tolerance;
  if (std::isfinite(sigma) && sigma > 0.0) {
    d.align_tolerance = std::clamp(kAlignSigmas * sigma, params_.track_tolerance,
                                   std::max(params_.track_tolerance, params_.touchdown_max_error));
  }

  d.search_height = params_.cruise_height;
  d.hover_height = params_.hover_height;
  d.blind_height = params_.touch_height;
  const BoardInput& b = in.board;
  const bool board = b.received && std::isfinite(b.fit_height) && b.fit_height > 0.0 &&
                     std::isfinite(b.detect_height) && b.detect_height > 0.0 &&
                     std::isfinite(b.footprint_half_per_m) && b.footprint_half_per_m > 0.0;
  if (board) {
    // A horizontal offset e needs e / footprint_half_per_m more height to keep the
    // outline in the image.
    const double offset_height = params_.track_tolerance / b.footprint_half_per_m;
    const double highest = kDetectMargin * b.detect_height;
    const double search_lowest =
        std::max(kSearchFitMargin * b.fit_height, kSearchUwbErrorM / b.footprint_half_per_m);
    // Decodability wins over the margins when the two conflict.
    d.search_height = std::min(std::max(params_.cruise_height, search_lowest), highest);
    const double hover_lowest = kHoverFitMargin * b.fit_height + offset_height;
    d.hover_height =
        std::min(std::max(params_.hover_height, hover_lowest), std::min(highest, d.search_height));
    d.blind_height = std::max(params_.touch_height, b.fit_height + offset_height);
  }
  if (!(d.search_height == derived_.search_height && d.hover_height == derived_.hover_height &&
        d.blind_height == derived_.blind_height)) {
    heights_changed_ = true;
  }
  derived_ = d;
}

double LandingStateMachine::descentScale(double error, double height) const {
  const double tolerance = descentTolerance(height);
  const double exit = params_.descent_exit_factor * tolerance;
  return std::clamp((exit - error) / std::max(exit - tolerance, 1e-6), 0.0, 1.0);
}

double LandingStateMachine::descentRate(double height) const {
  const double h = std::isfinite(height) ? std::max(height, 0.0) : 0.0;
  return std::min(params_.descent_rate_min + params_.descent_rate_per_m * h,
                  params_.descent_rate_max);
}

double LandingStateMachine::blindAwareRate(double height) const {
  // Below the height at which the board still fits the image the descent ends on the
  // prediction, whose error grows with its horizon (a pad's unmodelled acceleration
  // a: a t^2 / 2): so it is flown at least at the contact's rate, the shortest horizon
  // the touchdown allows (random_100 of eval-random seed 1, a swaying pad: 43 cm at a
  // 2.2 s blind descent at the schedule's 0.3-0.4 m/s).
  const double rate = descentRate(height);
  if (std::isfinite(height) && height < derived_.blind_height) {
    return std::max(rate, params_.touchdown_rate);
  }
  return rate;
}

double LandingStateMachine::touchdownTimeout() const {
  // touchdown_timeout_s covers the contact from touch_height at touchdown_rate. From a
  // blind height the descent takes (height - touch_height) / rate longer, and the pauses
  // for alignment take up to kTouchdownWaitResponses response times (6 s for the longest
  // lead, 2 s, where touchdown_timeout_s is 4 s).
  const double blind_descent =
      std::isfinite(touchdown_entry_height_)
          ? std::max(0.0, touchdown_entry_height_ - params_.touch_height) / params_.touchdown_rate
          : 0.0;
  return params_.touchdown_timeout_s + blind_descent + touchdownWaitBudget();
}

double LandingStateMachine::touchdownWaitBudget() const {
  return kTouchdownWaitResponses * std::max(derived_.lead_s, 0.05);
}

double LandingStateMachine::pushTime() const {
  // A free vehicle commanded down at rate r >= 2 x landed_speed from a hover passes
  // landed_speed after its dead time and at most tau ln 2 (first-order lag: r (1 -
  // exp(-t / tau)) = landed_speed); until then "still" proves nothing. A slow vehicle
  // (tau 1 s, dead time 0.2 s) resuming from a pause at a faded rate of 0.11 m/s is still
  // 0.04 m/s after landed_time_s twice over: in the air, not on the pad. The horizontal
  // response identified stands for the vertical one; unidentified, the lead is taken as
  // all lag.
  const double tau = derived_.response_identified ? derived_.vehicle_tau : derived_.lead_s;
  const double dead = derived_.response_identified ? derived_.vehicle_dead_time : 0.0;
  return std::max(params_.landed_time_s, dead + tau * std::log(2.0));
}

Eigen::Vector3d LandingStateMachine::trackCommand(const Inputs& in, const Freshness& f,
                                                  double setpoint_z, double height, double dt) {
  Eigen::Vector2d relative;
  if (!padRelative(in, f, &relative)) return Eigen::Vector3d::Zero();
  return guidance_.track(relative, height, setpoint_z, in.target.pad_velocity, padAcceleration(in),
                         derived_.lead_s, dt);
}

// --- UWB_GUIDANCE and FOLLOW ------------------------------------------------------------

bool LandingStateMachine::checkGuidance(const Inputs& in, const Freshness& f) {
  // UWB stale (no fix fused by the estimator within uwb_timeout_s: a localizer behind for a
  // moment, a few lost epochs, the pad's tag out of range) first hovers for stale_grace_s,
  // then HOLD. Only UWB: a tag in view is the estimate too, but guidance must find the pad
  // without one.
  const bool acquire = state_ == State::kUwbGuidance;
  if (!f.uwb) {
    const TargetInput& t = in.target;
    const bool ever = t.received && std::isfinite(t.uwb_age);
    if (beyondGrace(ever, t.stamp - t.uwb_age, params_.uwb_timeout_s, in.now)) {
      transition(State::kHold, "uwb_stale", in.now);
      return false;
    }
  }
  if (acquire && f.target) {
    transition(State::kTracking, "tag_acquired", in.now);
    return false;
  }
  if (!f.uwb) {
    uwb_hovering_ = true;
    reason_ = "uwb_stale, hovering";
    return true;
  }
  if (state_ == State::kFollow && in.now - state_since_ > params_.follow_timeout_s) {
    transition(State::kHold, "follow_timeout", in.now);
    return false;
  }
  if (uwb_hovering_) {
    uwb_hovering_ = false;
    reason_ = "uwb_resumed";
  }
  // Over the pad (inside the camera's footprint at the search height) and still no
  // detection: the tag is not where UWB says, or not decodable; retry, bounded.
  const double footprint = in.board.received && in.board.footprint_half_per_m > 0.0
                               ? in.board.footprint_half_per_m * derived_.search_height
                               : kSearchUwbErrorM;
  const double distance = in.target.position.head<2>().norm();
  if (acquire &&
      heldFor(distance <= footprint, in.now, params_.acquire_timeout_s, &acquire_since_)) {
    fallBack("tag_not_found", in.now);
    return false;
  }
  return true;
}

Eigen::Vector3d LandingStateMachine::runGuidance(const Inputs& in, const Freshness& f,
                                                 double pad_height) const {
  // Before a tag pose the pad's height is UWB's, decimetres to metres off where the anchors
  // are low (random_094 of eval-random seed 1: 3.8 m estimated at 0.8 m over the ground,
  // which the vehicle then touched beside the pad). The search height is kept above the
  // lower of the pad and the surface under the rangefinder: the ground beside a raised pad
  // reads higher than the pad and changes nothing, a wrong pad height is caught by it.
  const bool recent = fresh(in.target.received, in.target.stamp, in.now, params_.target_timeout_s);
  // A range is positive; 0 is a publisher that does not fill the field (a message's
  // default: older bags, other estimators), not a vehicle on the ground.
  const double clearance = recent && in.target.clearance > 0.0 ? in.target.clearance : kNaN;
  const double height = std::fmin(pad_height, clearance);  // the one known if one is NaN
  if (!f.uwb) {                                            // hovering at the search height
    Eigen::Vector3d command = Eigen::Vector3d::Zero();
    if (std::isfinite(height)) command.z() = params_.uwb_kp_z * (derived_.search_height - height);
    return command;
  }
  // The estimate's relative position (the level frame has map's ENU axes): the UWB fixes'
  // difference with their bias, smoothed with the vehicle's velocity and predicted to now.
  return guidance_.approach(in.target.position.head<2>(), height, derived_.search_height,
                            in.target.pad_velocity);
}

// --- TRACKING ---------------------------------------------------------------------------

bool LandingStateMachine::checkTracking(const Inputs& in, const Freshness& f, double height,
                                        double dt) {
  if (!f.target) {
    fallBack("tag_lost", in.now);
    return false;
  }
  Eigen::Vector2d relative;
  padRelative(in, f, &relative);
  if (align_budget_ < 0.0) {
    // The time to align: close the initial error at the speed the vehicle has beyond
    // the pad's, then settle within align_settle_responses response times.
    const double closing =
        std::max(params_.max_horizontal_speed - in.target.pad_velocity.norm(), kMinClosingSpeed);
    align_budget_ = params_.track_dwell_s + 2.0 * relative.norm() / closing +
                    params_.align_settle_responses * std::max(derived_.lead_s, 0.05);
  }
  align_spent_ += dt;
  if (align_spent_ > align_budget_) {
    fallBack("align_timeout", in.now);
    return false;
  }
  const bool aligned = relative.norm() <= derived_.align_tolerance && std::isfinite(height) &&
                       std::abs(height - track_height_) <= params_.track_height_tolerance;
  if (heldFor(aligned, in.now, params_.track_dwell_s, &dwell_since_)) {
    transition(State::kDescending, "aligned", in.now);
    return false;
  }
  return true;
}

Eigen::Vector3d LandingStateMachine::runTracking(const Inputs& in, const Freshness& f,
                                                 double height, double dt) {
  return trackCommand(in, f, track_height_, height, dt);
}

// --- DESCENDING -------------------------------------------------------------------------

bool LandingStateMachine::checkDescending(const Inputs& in, const Freshness& f, double height,
                                          double dt) {
  if (!f.target) {
    if (std::isfinite(height) && height < params_.touch_height) {
      transition(State::kTouchdown, "tag_lost_low", in.now);
    } else if (std::isfinite(height) && height < derived_.blind_height && f.estimate) {
      // Below the height at which the board still fits the image the loss is expected:
      // the rest of the descent is flown on the estimate's prediction.
      transition(State::kTouchdown, "tag_lost_below_fit_height", in.now);
    } else {
      fallBack("tag_lost_high", in.now);
    }
    return false;
  }
  if (leftThePad(in, f)) {
    fallBack("left_the_pad", in.now);
    return false;
  }
  // The descent from the tracking height at the slowest scheduled rate, twice over (the
  // rate fades while the error grows): longer is a descent that does not progress.
  descent_spent_ += dt;
  const double descent_budget =
      2.0 * std::max(derived_.hover_height, params_.touch_height) / params_.descent_rate_min +
      params_.descent_exit_s;
  if (descent_spent_ > descent_budget) {
    fallBack("descent_timeout", in.now);
    return false;
  }
  Eigen::Vector2d relative;
  padRelative(in, f, &relative);
  const double error = relative.norm();
  const double exit = params_.descent_exit_factor * descentTolerance(height);
  if (heldFor(error > exit, in.now, params_.descent_exit_s, &exit_since_)) {
    transition(State::kTracking, "error_grew", in.now);
    track_height_ = std::clamp(height, derived_.blind_height, derived_.hover_height);
    return false;
  }
  // Below h_touch, near the pad: the contact is close, and whether it is safe is
  // TOUCHDOWN's call (disarm or retry); staying here could touch down undecided.
  if (std::isfinite(height) && height < params_.touch_height &&
      error <= params_.touchdown_max_error) {
    transition(State::kTouchdown, "below_touch_height", in.now);
    return false;
  }
  return true;
}

Eigen::Vector3d LandingStateMachine::runDescending(const Inputs& in, const Freshness& f,
                                                   double height, double dt) {
  // The z setpoint equals the measurement: the vertical loop is replaced by the
  // scheduled rate but keeps its derivative state continuous for a return to TRACKING.
  Eigen::Vector3d command = trackCommand(in, f, height, height, dt);
  Eigen::Vector2d relative;
  padRelative(in, f, &relative);
  // Full rate inside the tolerance, fading to zero at the exit threshold, so a
  // growing error first stops the descent before it aborts it; but only an error
  // measured (target_seen): a predicted one grows with every second of waiting.
  const double scale = f.target_seen ? descentScale(relative.norm(), height) : 1.0;
  command.z() = -blindAwareRate(height) * scale;
  return command;
}

// --- TOUCHDOWN --------------------------------------------------------------------------

bool LandingStateMachine::checkTouchdown(const Inputs& in, const Freshness& f, double height,
                                         double dt, Output* out) {
  const double now = in.now;
  Eigen::Vector2d relative;
  if (!padRelative(in, f, &relative)) {
    fallBack("touchdown_no_estimate", now);
    return false;
  }
  if (disarm_requested_) {
    if (now - first_disarm_request_ > params_.disarm_timeout_s) {
      transition(State::kHold, "disarm_timeout", now);
      return false;
    }
    return true;  // on the pad, pushing down until the autopilot disarms
  }
  if (leftThePad(in, f)) {
    // Whatever the estimate says: the rangefinder is over the ground beside the pad.
    fallBack("left_the_pad", now);
    return false;
  }
  const double error = relative.norm();
  // The last 0.3 m take about a second, less than a slow vehicle (tau 0.75-1 s) needs to
  // remove an offset it brought from DESCENDING or a gust gave it: so the descent goes on
  // only while aligned, at this height's tolerance, fading to a hover at the exit
  // threshold exactly as DESCENDING's does, and resumes once the law has re-centred it.
  // Only while the tag is seen: a blind estimate drifts with every second of dead
  // reckoning, so waiting on it makes it worse (random_023 of seed 1, a 1.54 m/s circle:
  // a blind pause ended in touchdown_unsafe at a contact the vehicle's lag made anyway).
  // And only for kTouchdownWaitResponses response times: a vehicle that cannot align
  // (random_031 of seed 1: 15 cm inside a 1.45 m/s circle, tau 0.87 s) otherwise waits
  // until touchdown_error or the timeout retries, where descending lands it on the pad
  // (disarm_max_error decides at the contact).
  const bool may_wait = f.target_seen && touchdown_waited_ < touchdownWaitBudget();
  touchdown_scale_ = may_wait ? descentScale(error, height) : 1.0;
  if (touchdown_scale_ < 1.0) touchdown_waited_ += dt;
  // "Still" means stopped by the pad only while a descent is commanded that a free vehicle
  // would visibly follow: twice the still band, for pushTime() (its lag) before it
  // counts. A hover paused for alignment is still too, in the air.
  const bool pushed =
      heldFor(params_.touchdown_rate * touchdown_scale_ >= 2.0 * params_.landed_speed, now,
              pushTime(), &pushing_since_);
  const double relative_speed = (in.target.pad_velocity - in.velocity.velocity.head<2>()).norm();
  const bool still = std::abs(in.velocity.velocity.z()) < params_.landed_speed;
  const bool landed = heldFor(still && pushed, now, params_.landed_time_s, &landed_since_);
  const bool low = landed || (std::isfinite(height) && height <= params_.disarm_height);
  if (low) {
    if (error <= params_.disarm_max_error && relative_speed <= params_.disarm_max_rel_speed) {
      disarm_requested_ = true;
      first_disarm_request_ = now;
      last_disarm_request_ = now;
      out->request_disarm = true;
      reason_ = landed ? "landed, disarming" : "below_disarm_height, disarming";
      return true;
    }
    fallBack("touchdown_unsafe", now);
    return false;
  }
  if (error > params_.touchdown_max_error) {
    fallBack("touchdown_error", now);
    return false;
  }
  if (now - state_since_ > touchdownTimeout()) {
    fallBack("touchdown_timeout", now);
    return false;
  }
  return true;
}

Eigen::Vector3d LandingStateMachine::runTouchdown(const Inputs& in, const Freshness& f,
                                                  double height, double dt, Output* out) {
  // Keep tracking and feeding the pad velocity forward down to the contact: the
  // horizontal error at contact is what the landing is judged on.
  Eigen::Vector3d command = trackCommand(in, f, height, height, dt);
  if (disarm_requested_) {
    // On the pad: keep pushing down until the autopilot disarms, asking again when due.
    if (!out->request_disarm) out->request_disarm = requestDue(&last_disarm_request_, in.now);
    command.z() = -params_.touchdown_rate;
    return command;
  }
  command.z() = -params_.touchdown_rate * touchdown_scale_;
  return command;
}

// --- dispatch -------------------------------------------------------------------------

void LandingStateMachine::checkState(const Inputs& in, const Freshness& f, double height, double dt,
                                     Output* out) {
  switch (state_) {
    case State::kUwbGuidance:
    case State::kFollow:
      checkGuidance(in, f);
      break;
    case State::kTracking:
      checkTracking(in, f, height, dt);
      break;
    case State::kDescending:
      checkDescending(in, f, height, dt);
      break;
    case State::kTouchdown:
      checkTouchdown(in, f, height, dt, out);
      break;
    default:
      break;
  }
}

Eigen::Vector3d LandingStateMachine::runState(const Inputs& in, const Freshness& f, double height,
                                              double dt, Output* out) {
  switch (state_) {
    case State::kUwbGuidance:
    case State::kFollow:
      return runGuidance(in, f, height);
    case State::kTracking:
      return runTracking(in, f, height, dt);
    case State::kDescending:
      return runDescending(in, f, height, dt);
    case State::kTouchdown:
      return runTouchdown(in, f, height, dt, out);
    case State::kHold:
      return hold(in.now);
    default:
      return Eigen::Vector3d::Zero();
  }
}

Eigen::Vector3d LandingStateMachine::hold(double now) const {
  Eigen::Vector3d command = Eigen::Vector3d::Zero();
  if (state_ == State::kHold && now - state_since_ < params_.hold_climb_s) {
    command.z() = params_.hold_climb_rate;
  }
  return command;
}

Output LandingStateMachine::update(const Inputs& in) {
  Output out;
  const double now = in.now;
  if (!ticked_) {
    ticked_ = true;
    first_tick_ = now;
    last_tick_ = now;
  }
  const double dt = std::clamp(now - last_tick_, 0.0, kMaxDt);
  last_tick_ = now;
  transitioned_ = false;

  derive(in);
  guidance_.setHorizontalGains(derived_.kp_xy, derived_.kd_xy);
  if (in.target.received && in.target.visible) {
    detections_.add(now, in.target.stamp - in.target.detection_age);
  }
  const Freshness f = freshness(in);
  const double height = estimateHeight(in, f);
  last_height_ = height;

  // As PX4's precland: the state's conditions are checked (at most one transition), then
  // the state in force is run (on a transition's tick, the new state's command).
  Eigen::Vector3d desired = Eigen::Vector3d::Zero();
  const bool flying = isActive(state_) && checkAutopilot(in, f, height, &out);
  if (flying) {
    checkState(in, f, height, dt, &out);
    desired = runState(in, f, height, dt, &out);
  }
  if (state_ == State::kHold) desired = hold(now);
  if (state_ == State::kDone || state_ == State::kIdle) desired.setZero();
  // retries_spent_action land: ask for the autopilot's landing while it still flies
  // our OFFBOARD setpoints; a pilot who switched to another mode is never overridden.
  if (state_ == State::kHold && land_requested_ && in.autopilot.armed &&
      in.autopilot.mode == params_.offboard_mode) {
    out.request_land = requestDue(&last_land_request_, now);
  }

  // While the law tracks the pad, what the vehicle does on top of its identified
  // response (a gust its autopilot has not rejected yet) is taken off the command
  // before it becomes a position error (velocity_disturbance.h).
  if (flying && tracksPad(state_)) {
    out.velocity_disturbance = disturbance_.estimate();
    out.disturbance_from_acceleration = disturbance_.fromAcceleration();
    out.acceleration_bias = disturbance_.accelerationBias();
    desired.head<2>() -= out.velocity_disturbance;
  }
  out.velocity_enu = limiter_.limit(desired, dt);
  // The response is identified only from ticks on which the autopilot flew our setpoints.
  if (flying && isActive(state_) && f.velocity) {
    const Eigen::Vector2d sent = out.velocity_enu.head<2>();
    const Eigen::Vector2d measured = in.velocity.velocity.head<2>();
    response_.add(now, sent, measured);
    const VelocityResponseEstimate& r = response_.estimate();
    if (derived_.response_identified) {
      const std::optional<Eigen::Vector2d> acceleration =
          f.acceleration ? std::optional<Eigen::Vector2d>(in.acceleration.acceleration)
                         : std::nullopt;
      disturbance_.add(now, sent, measured, r.tau, r.dead_time, acceleration);
    } else {
      disturbance_.reset();
    }
  } else {
    response_.clearSamples();
    disturbance_.reset();
  }
  out.yaw_rate = 0.0;  // heading is not controlled: LandingTarget carries no pad yaw
  out.state = state_;
  out.reason = reason_;
  out.transitioned = transitioned_;
  out.retries = retries_;
  out.time_in_state = now - state_since_;
  out.height = height;
  out.derived = derived_;

  // The error shown is the one the states act on: the estimate's.
  Eigen::Vector2d relative;
  const bool known = padRelative(in, f, &relative);
  if (known && f.pose) {
    const Eigen::Vector2d error_bs = yawRotation(in.pose.yaw).transpose() * relative;
    out.error_x = error_bs.x();
    out.error_y = error_bs.y();
  } else {
    out.error_x = out.error_y = kNaN;
  }
  return out;
}

}  // namespace landing_fsm
