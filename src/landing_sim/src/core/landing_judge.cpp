#include "landing_sim/landing_judge.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace landing_sim {

LandingJudge::LandingJudge(const Scenario& scenario)
    : duration_s_(scenario.duration_s),
      gear_height_(scenario.vehicle.gear_height),
      max_touchdown_speed_(scenario.vehicle.max_touchdown_speed),
      surface_(scenario.platform) {}

Eigen::Vector3d LandingJudge::restingPosition(const PadState& pad) const {
  return on_pad_ ? Eigen::Vector3d(pad.worldFromPad() * contact_point_) : contact_point_;
}

bool LandingJudge::update(double t, const VehicleState& vehicle, bool armed, const PadState& pad) {
  if (finished_) return false;
  if (in_contact_) {
    if (!armed || t - contact_time_ >= kDisarmGraceS) finish(t, armed);
    return false;
  }
  const Eigen::Vector3d& p = vehicle.position;
  const double surface = surface_.heightAt(p, pad);
  if (was_armed_ && !armed && std::isnan(disarm_height_)) {
    disarm_height_ = std::max(0.0, p.z() - gear_height_ - surface);
  }
  was_armed_ = armed;
  if (p.z() - gear_height_ > surface) {
    if (t >= duration_s_) {
      const Eigen::Vector3d e = pad.toPad(p);
      outcome_ = LandingOutcome{};
      outcome_.reason = "timeout after " + std::to_string(static_cast<int>(duration_s_)) + " s";
      outcome_.error_x = e.x();
      outcome_.error_y = e.y();
      outcome_.touchdown_speed = NAN;
      outcome_.flight_time = outcome_.end_time = t;
      outcome_.disarm_height = disarm_height_;
      finished_ = true;
    }
    return false;
  }
  in_contact_ = true;
  on_pad_ = surface_.onPad(p, pad);
  contact_time_ = t;
  const Eigen::Vector3d rest(p.x(), p.y(), surface + gear_height_);
  contact_point_ = on_pad_ ? pad.toPad(rest) : rest;
  const Eigen::Vector3d e = pad.toPad(p);
  outcome_.error_x = e.x();
  outcome_.error_y = e.y();
  outcome_.touchdown_speed = -(vehicle.velocity.z() - (on_pad_ ? pad.velocity.z() : 0.0));
  outcome_.flight_time = t;
  if (!armed) finish(t, armed);
  return true;
}

void LandingJudge::finish(double t, bool armed) {
  finished_ = true;
  outcome_.end_time = t;
  outcome_.disarm_height = disarm_height_;
  std::ostringstream why;
  if (!on_pad_) {
    why << "missed the pad (touched the ground " << std::hypot(outcome_.error_x, outcome_.error_y)
        << " m from the tag centre)";
  } else if (outcome_.touchdown_speed > max_touchdown_speed_) {
    why << "touchdown too fast (" << outcome_.touchdown_speed << " m/s > " << max_touchdown_speed_
        << " m/s)";
  } else if (armed) {
    why << "still armed " << kDisarmGraceS << " s after touchdown";
  } else {
    outcome_.success = true;
    why << "landed";
  }
  outcome_.reason = why.str();
}

}  // namespace landing_sim
