#include "landing_sim/simulation.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "landing_sim/random_streams.h"

namespace landing_sim {

Simulation::Simulation(const Scenario& scenario, double physics_rate_hz)
    : scenario_(scenario),
      rate_hz_(physics_rate_hz),
      faults_(scenario.faults, scenario.uwb.anchors.size()),
      platform_(scenario.platform),
      pad_(platform_.at(0.0)),
      wind_(scenario.wind, scenario.seed),
      vehicle_(scenario.vehicle, scenario.vehicle.start, scenario.vehicle.yaw_deg * M_PI / 180.0),
      estimator_(scenario.autopilot, scenario.vehicle.start, scenario.seed),
      autopilot_(scenario.autopilot, scenario.vehicle.max_speed, Eigen::Vector3d::Zero()),
      rangefinder_(scenario.autopilot, WorldSurface(scenario.platform), scenario.seed),
      uwb_vehicle_(scenario.uwb, makeRng(scenario.seed, RngStream::kUwbVehicleTag)),
      uwb_pad_(scenario.uwb, makeRng(scenario.seed, RngStream::kUwbPadTag)),
      judge_(scenario) {
  const double fastest =
      std::max({scenario.camera.rate_hz, scenario.uwb.rate_hz, kRangefinderRateHz});
  if (!(std::isfinite(physics_rate_hz) && physics_rate_hz >= fastest)) {
    throw std::invalid_argument("physics rate must be >= the fastest sensor rate (" +
                                std::to_string(fastest) + " Hz), got " +
                                std::to_string(physics_rate_hz));
  }
}

// An epoch k of a sensor at rate_hz is due at the first physics step at or after
// k / rate_hz.
bool Simulation::due(std::int64_t* next_index, double rate_hz) {
  const double t_next = static_cast<double>(*next_index) / rate_hz;
  if (time() + 1e-9 < t_next) return false;
  ++*next_index;
  return true;
}

void Simulation::step() {
  if (judge_.finished()) return;
  const double dt = this->dt();
  const double t0 = time();
  autopilot_.update(t0, estimator_.position());
  const VehicleCommand command = autopilot_.command(estimator_.position());
  const Eigen::Vector2d gust = faults_.windGust(t0);
  const Eigen::Vector3d wind = wind_.step(dt) + Eigen::Vector3d(gust.x(), gust.y(), 0.0);
  wind_now_ = wind;
  if (!judge_.inContact()) {
    vehicle_.step(dt, command, wind, estimator_.velocityBias());
  }
  ++step_;
  const double t = time();
  stepPadManeuver(t0, dt);
  pad_ = platform_.at(t);
  pad_.position += maneuver_offset_;
  pad_.velocity += maneuver_velocity_;
  pad_.yaw += maneuver_yaw_;
  pad_.yaw_rate += maneuver_yaw_rate_;
  if (judge_.inContact()) {
    vehicle_.rest(judge_.restingPosition(pad_),
                  judge_.contactOnPad() ? pad_.velocity : Eigen::Vector3d::Zero());
  }
  if (judge_.update(t, vehicle_.state(), autopilot_.armed(), pad_)) {
    vehicle_.rest(judge_.restingPosition(pad_),
                  judge_.contactOnPad() ? pad_.velocity : Eigen::Vector3d::Zero());
    autopilot_.onTouchdown(t);
    judge_.update(t, vehicle_.state(), autopilot_.armed(), pad_);
  }
  faults_.update(t, vehicle_.state().position.z() - pad_.position.z());
  applyStartedFaults(t);
  estimator_.step(dt, vehicle_.state().position, vehicle_.state().velocity);

  const VehicleState& v = vehicle_.state();
  if (due(&next_uwb_, scenario_.uwb.rate_hz)) {
    const UwbFaultState f = faults_.uwb(t);
    UwbFaultState pad_f = f;
    if (faults_.padUwbDown(t)) pad_f.anchor_down.assign(pad_f.anchor_down.size(), true);
    uwb_epoch_ =
        UwbEpoch{t, uwb_vehicle_.measure(v.position, f), uwb_pad_.measure(pad_.position, pad_f)};
  }
  if (due(&next_camera_, scenario_.camera.rate_hz)) {
    CameraCapture c;
    c.time = t;
    c.world_from_base.translate(v.position);
    c.world_from_base.rotate(v.orientation());
    c.pad = pad_;
    camera_capture_ = c;
  }
  if (due(&next_rangefinder_, kRangefinderRateHz)) {
    rangefinder_reading_ =
        RangefinderReading{t, rangefinder_.measure(v.position, v.orientation(), pad_)};
  }
}

void Simulation::applyStartedFaults(double t) {
  for (const Fault& f : faults_.takeStarted()) {
    switch (f.kind) {
      case FaultKind::kPilotTakeover:
        autopilot_.pilotTakeover(t, f.mode, estimator_.position());
        break;
      case FaultKind::kPositionJump:
        estimator_.jump(f.offset);
        break;
      case FaultKind::kOperatorAbort:
      case FaultKind::kOperatorStart:
        operator_commands_.push_back(f.kind);
        break;
      default:
        break;  // the others act while active, through the schedule's queries
    }
  }
}

// The pad speeds up along its heading by `accel` and turns its velocity and heading at
// the yaw rate, on top of its scripted motion.
void Simulation::stepPadManeuver(double t, double dt) {
  double accel = 0.0, yaw_rate = 0.0;
  faults_.padManeuver(t, &accel, &yaw_rate);
  maneuver_yaw_rate_ = yaw_rate;
  if (accel == 0.0 && yaw_rate == 0.0) {
    maneuver_offset_ += maneuver_velocity_ * dt;
    return;
  }
  const PadState base = platform_.at(t);
  const double heading = base.yaw + maneuver_yaw_;
  const Eigen::Vector3d along(std::cos(heading), std::sin(heading), 0.0);
  const Eigen::Vector3d total = base.velocity + maneuver_velocity_;
  const double c = std::cos(yaw_rate * dt), s = std::sin(yaw_rate * dt);
  const Eigen::Vector3d turned(c * total.x() - s * total.y(), s * total.x() + c * total.y(),
                               total.z());
  maneuver_velocity_ += (turned - total) + accel * dt * along;
  maneuver_offset_ += maneuver_velocity_ * dt;
  maneuver_yaw_ += yaw_rate * dt;
}

std::vector<FaultKind> Simulation::takeOperatorCommands() {
  return std::exchange(operator_commands_, {});
}

void Simulation::onSetpoint(const Eigen::Vector3d& velocity_enu, double yaw_rate) {
  autopilot_.onSetpoint(time(), velocity_enu, yaw_rate);
}

bool Simulation::requestMode(const std::string& mode, std::string* why) {
  return autopilot_.requestMode(time(), mode, faults_.offboardRejected(time()),
                                estimator_.position(), why);
}

bool Simulation::requestArming(bool arm, std::string* why) {
  if (faults_.armingRejected(time())) {
    *why = std::string(arm ? "arming" : "disarming") + " refused (fault arming_reject)";
    return false;
  }
  return autopilot_.requestArming(time(), arm, !judge_.inContact(), why);
}

std::optional<UwbEpoch> Simulation::takeUwbEpoch() {
  return std::exchange(uwb_epoch_, std::nullopt);
}

std::optional<CameraCapture> Simulation::takeCameraCapture() {
  return std::exchange(camera_capture_, std::nullopt);
}

std::optional<RangefinderReading> Simulation::takeRangefinder() {
  return std::exchange(rangefinder_reading_, std::nullopt);
}

}  // namespace landing_sim
