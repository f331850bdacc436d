// The landing state machine (ARCHITECTURE.md, the paper's section 4 modes plus
// failsafes) as a pure function of the input snapshot:
//
//   IDLE -start-> UWB_GUIDANCE -tag_acquired-> TRACKING -aligned-> DESCENDING
//   DESCENDING -error_grew-> TRACKING
//   DESCENDING -below_touch_height / tag_lost_low-> TOUCHDOWN -(disarm)-> DONE
//   TRACKING/DESCENDING/TOUCHDOWN -tag_lost / unsafe-> UWB_GUIDANCE (bounded retries)
//   retries spent -> FOLLOW (the pad on UWB), HOLD, or HOLD + autopilot landing
//   (~retries_spent_action); FOLLOW -follow_timeout-> HOLD, -start-> UWB_GUIDANCE
//   any active -stale input / abort / OFFBOARD lost-> HOLD
//
// Heights and tolerances are derived each tick (derive()) from the board's visibility
// (tag_servo/board_visibility), the estimate's uncertainty and the identified vehicle
// response; the parameters are the preferred values within what the geometry allows.
//
// It owns the tracking law and the command limiter, so every command it returns is
// saturated and slew-limited. Time comes only from Inputs::now.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <string>

#include "landing_fsm/command_limiter.h"
#include "landing_fsm/detection_rhythm.h"
#include "landing_fsm/guidance_law.h"
#include "landing_fsm/params.h"
#include "landing_fsm/types.h"
#include "landing_fsm/velocity_disturbance.h"
#include "landing_fsm/velocity_response.h"

namespace landing_fsm {

class LandingStateMachine {
 public:
  explicit LandingStateMachine(const Params& params = Params());

  // Live retuning (dynamic_reconfigure); the caller validates first.
  void setParams(const Params& params);
  const Params& params() const { return params_; }

  // Operator commands at time `now`. False (with `why`) when refused.
  bool start(double now, std::string* why);
  bool abort(double now, std::string* why);

  Output update(const Inputs& in);

  State state() const { return state_; }
  const Derived& derived() const { return derived_; }
  // True once after the derived heights changed (the ROS layer logs them).
  bool takeHeightsChanged() {
    const bool changed = heights_changed_;
    heights_changed_ = false;
    return changed;
  }
  unsigned retries() const { return retries_; }

 private:
  // Freshness of every input at this tick. `estimate`: pad_estimator has a current
  // estimate of the pad (seen or predicted blind); `target`: the tag counts as seen.
  // `uwb`: the estimate has a UWB fix within uwb_timeout_s.
  struct Freshness {
    bool autopilot = false, pose = false, velocity = false, acceleration = false, estimate = false,
         target = false, uwb = false;
    // target, and a detection is coming in: the error is measured, not only predicted.
    bool target_seen = false;
  };

  void transition(State next, const std::string& reason, double now);
  void derive(const Inputs& in);
  void fallBack(const std::string& reason, double now);
  Freshness freshness(const Inputs& in) const;
  // The estimator's pad acceleration, bounded (zero when it has none).
  Eigen::Vector2d padAcceleration(const Inputs& in) const;
  // m above the pad, the estimator's (NaN without one).
  double estimateHeight(const Inputs& in, const Freshness& fresh) const;
  // The rangefinder saw the pad's edge: the vehicle is over the ground below a raised pad.
  bool leftThePad(const Inputs& in, const Freshness& fresh) const;
  // Relative pad position (ENU) now, the estimator's; false when it has none.
  bool padRelative(const Inputs& in, const Freshness& fresh, Eigen::Vector2d* relative) const;
  // Returns false when the machine left the state (a failsafe fired).
  bool checkAutopilot(const Inputs& in, const Freshness& fresh, double height, Output* out);
  // One function checks each state's conditions (its transitions; false when it left the
  // state), one runs it (its command; requests on `out`).
  void checkState(const Inputs& in, const Freshness& fresh, double height, double dt, Output* out);
  Eigen::Vector3d runState(const Inputs& in, const Freshness& fresh, double height, double dt,
                           Output* out);
  bool checkGuidance(const Inputs& in, const Freshness& fresh);
  Eigen::Vector3d runGuidance(const Inputs& in, const Freshness& fresh, double height) const;
  bool checkTracking(const Inputs& in, const Freshness& fresh, double height, double dt);
  Eigen::Vector3d runTracking(const Inputs& in, const Freshness& fresh, double height, double dt);
  bool checkDescending(const Inputs& in, const Freshness& fresh, double height, double dt);
  Eigen::Vector3d runDescending(const Inputs& in, const Freshness& fresh, double height, double dt);
  bool checkTouchdown(const Inputs& in, const Freshness& fresh, double height, double dt,
                      Output* out);
  Eigen::Vector3d runTouchdown(const Inputs& in, const Freshness& fresh, double height, double dt,
                               Output* out);
  Eigen::Vector3d hold(double now) const;
  // The tracking law on the estimate, at setpoint_z (zero without an estimate).
  Eigen::Vector3d trackCommand(const Inputs& in, const Freshness& fresh, double setpoint_z,
                               double height, double dt);
  double descentTolerance(double height) const;
  // Fraction of the scheduled descent rate at this error and height: 1 inside
  // descentTolerance, fading to 0 at descent_exit_factor times it (DESCENDING, TOUCHDOWN).
  double descentScale(double error, double height) const;
  double descentRate(double height) const;
  // DESCENDING's rate: the schedule's, and at least touchdown_rate below blind_height.
  double blindAwareRate(double height) const;
  // s a descent must be commanded before a still vehicle counts as standing on the pad.
  double pushTime() const;
  // s in TOUCHDOWN without a safe disarm before it retries (touchdown_timeout_s and the
  // time the blind descent and the pauses take).
  double touchdownTimeout() const;
  // s TOUCHDOWN may pause for alignment in all: kTouchdownWaitResponses response times.
  double touchdownWaitBudget() const;
  bool requestDue(double* last_request, double now) const;
  // True when an input last stamped at `stamp` is older than timeout +
  // stale_grace_s, or, never received, the state began handshake_timeout_s ago.
  bool beyondGrace(bool received, double stamp, double timeout, double now) const;

  Params params_;
  GuidanceLaw guidance_;
  CommandLimiter limiter_;

  State state_ = State::kIdle;
  std::string reason_ = "init";
  double state_since_ = 0.0;
  bool transitioned_ = false;
  bool ticked_ = false;
  double first_tick_ = 0.0;
  double last_tick_ = 0.0;
  unsigned retries_ = 0;

  // Handshake: OFFBOARD (and armed) confirmed since the last start.
  bool confirmed_ = false;
  double last_offboard_request_ = -1e9;
  double last_arm_request_ = -1e9;
  double last_disarm_request_ = -1e9;
  bool disarm_requested_ = false;
  double first_disarm_request_ = 0.0;

  double dwell_since_ = -1.0;      // < 0: error outside the tolerance
  double exit_since_ = -1.0;       // < 0: error inside the descent exit threshold
  double landed_since_ = -1.0;     // < 0: vehicle still moving vertically
  double pushing_since_ = -1.0;    // < 0: TOUCHDOWN not commanding a clear descent (paused)
  double touchdown_waited_ = 0.0;  // s TOUCHDOWN's descent was held back for alignment
  double touchdown_scale_ = 1.0;   // this tick's fraction of touchdown_rate (checkTouchdown)
  double track_height_ = 0.0;      // m, height TRACKING holds
  bool uwb_hovering_ = false;      // UWB_GUIDANCE hovering through a stale fix (grace)
  bool stale_hovering_ = false;    // hovering through stale pose / velocity (grace)

  Derived derived_;
  bool heights_changed_ = false;
  VelocityResponse response_;
  VelocityDisturbance disturbance_;  // runs on response_'s model, once identified
  // s, this attempt's TRACKING time budget (< 0: not yet set) and the time spent in
  // TRACKING and DESCENDING so far (every cycle between them counts).
  double align_budget_ = -1.0, align_spent_ = 0.0, descent_spent_ = 0.0;
  double acquire_since_ = -1.0;  // < 0: not over the pad in UWB_GUIDANCE
  double last_height_ = std::numeric_limits<double>::quiet_NaN();
  double touchdown_entry_height_ = std::numeric_limits<double>::quiet_NaN();
  bool land_requested_ = false;  // retries_spent_action land: HOLD asks for land_mode
  double last_land_request_ = -1e9;

  DetectionRhythm detections_;
};

}  // namespace landing_fsm
