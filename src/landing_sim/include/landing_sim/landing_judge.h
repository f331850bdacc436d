// Ends a trial and grades it. The first contact of the landing gear
// (vehicle centre - gear_height) with the pad top or the ground is the touchdown;
// the vehicle then rests there and the trial ends as soon as it is disarmed, or
// kDisarmGraceS after contact if it is not. Success = contact on the pad, disarmed,
// vertical contact speed <= vehicle.max_touchdown_speed. The error is the vehicle
// centre minus the main tag's centre (the pad centre) in the pad frame, at contact.
// No contact within duration_s is a failure ("timeout"), reported with the error
// at that moment.
#pragma once

#include <cmath>
#include <string>

#include "landing_sim/platform_motion.h"
#include "landing_sim/scenario.h"
#include "landing_sim/vehicle.h"
#include "landing_sim/world_surface.h"

namespace landing_sim {

struct LandingOutcome {
  bool success = false;
  std::string reason;
  double error_x = 0.0;  // m, pad frame
  double error_y = 0.0;
  double touchdown_speed = 0.0;  // m/s, downward, relative to the surface (NaN: no contact)
  double flight_time = 0.0;      // s from the start to touchdown (or to the timeout)
  double end_time = 0.0;         // s, when the trial ended
  // m, landing gear above the surface below when the motors were disarmed in the air
  // (NaN: never disarmed in the air); the vehicle then falls.
  double disarm_height = NAN;
};

class LandingJudge {
 public:
  static constexpr double kDisarmGraceS = 1.0;

  explicit LandingJudge(const Scenario& scenario);

  // After each physics step. Returns true at the step of first contact; the caller
  // must then keep the vehicle at restingPosition().
  bool update(double t, const VehicleState& vehicle, bool armed, const PadState& pad);

  bool inContact() const { return in_contact_; }
  bool finished() const { return finished_; }
  const LandingOutcome& outcome() const { return outcome_; }
  // Where the resting vehicle is now (it moves with the pad it landed on).
  Eigen::Vector3d restingPosition(const PadState& pad) const;
  bool contactOnPad() const { return on_pad_; }

 private:
  void finish(double t, bool armed);
  double duration_s_;
  double gear_height_;
  double max_touchdown_speed_;
  WorldSurface surface_;
  bool in_contact_ = false;
  bool was_armed_ = true;
  double disarm_height_ = NAN;
  bool on_pad_ = false;
  bool finished_ = false;
  double contact_time_ = 0.0;
  Eigen::Vector3d contact_point_ = Eigen::Vector3d::Zero();  // vehicle centre; pad frame if on_pad_
  LandingOutcome outcome_;
};

}  // namespace landing_sim
