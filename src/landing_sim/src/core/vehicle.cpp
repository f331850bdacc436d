#include "landing_sim/vehicle.h"

#include <algorithm>
#include <cmath>

namespace landing_sim {

Eigen::Quaterniond VehicleState::orientation() const {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

Eigen::Vector3d VehicleState::specificForce() const {
  return orientation().conjugate() * (acceleration + Eigen::Vector3d(0.0, 0.0, kGravity));
}

void tiltForThrust(const Eigen::Vector3d& thrust_accel, double yaw, double* roll, double* pitch) {
  // Specific force in the heading frame (x forward, y left, z up); body z must
  // point along it: z_b = (cos r sin p, -sin r, cos r cos p).
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double fwd = c * thrust_accel.x() + s * thrust_accel.y();
  const double left = -s * thrust_accel.x() + c * thrust_accel.y();
  const double up = kGravity + thrust_accel.z();
  *pitch = std::atan2(fwd, up);
  *roll = std::atan2(-left, std::hypot(fwd, up));
}

Vehicle::Vehicle(const VehicleConfig& config, const Eigen::Vector3d& start, double yaw)
    : config_(config) {
  state_.position = start;
  state_.yaw = yaw;
}

void Vehicle::step(double dt, const VehicleCommand& command, const Eigen::Vector3d& wind,
                   const Eigen::Vector3d& velocity_bias) {
  const Eigen::Quaterniond q_before = state_.orientation();
  const Eigen::Vector3d drag = -config_.drag * (state_.velocity - wind);
  wind_estimate_ += (1.0 - std::exp(-dt / config_.wind_reject_tau_s)) * (wind - wind_estimate_);

  if (command.motors_on) {
    Eigen::Vector3d v_sp = command.velocity;
    const double h = v_sp.head<2>().norm();
    if (h > config_.max_speed) v_sp.head<2>() *= config_.max_speed / h;
    v_sp.z() = std::clamp(v_sp.z(), -config_.max_speed, config_.max_speed);
    const Eigen::Vector3d v_est = state_.velocity + velocity_bias;
    // Gain of the exact discretisation of v' = (v_sp - v) / tau over one step.
    const double gain = (1.0 - std::exp(-dt / config_.tau_s)) / dt;
    Eigen::Vector3d thrust = gain * (v_sp - v_est) + config_.drag * (v_est - wind_estimate_);
    const double norm = thrust.norm();
    if (norm > config_.max_accel) thrust *= config_.max_accel / norm;
    // Tilting takes the attitude loop's time; collective thrust is taken as immediate.
    Eigen::Vector3d& delivered = state_.thrust_accel;
    delivered.head<2>() +=
        (1.0 - std::exp(-dt / config_.attitude_tau_s)) * (thrust.head<2>() - delivered.head<2>());
    delivered.z() = thrust.z();
    state_.acceleration = delivered + drag;
    tiltForThrust(delivered, state_.yaw, &state_.roll, &state_.pitch);
    const double rate_sp = std::clamp(command.yaw_rate, -kMaxYawRate, kMaxYawRate);
    state_.yaw_rate += (1.0 - std::exp(-dt / config_.tau_s)) * (rate_sp - state_.yaw_rate);
  } else {
    // No thrust: ballistic, attitude frozen where the motors stopped.
    state_.thrust_accel = Eigen::Vector3d(0.0, 0.0, -kGravity);
    state_.acceleration = state_.thrust_accel + drag;
    state_.yaw_rate = 0.0;
  }
  state_.position += state_.velocity * dt + 0.5 * state_.acceleration * dt * dt;
  state_.velocity += state_.acceleration * dt;
  state_.yaw = std::remainder(state_.yaw + state_.yaw_rate * dt, 2.0 * M_PI);

  const Eigen::AngleAxisd delta(q_before.conjugate() * state_.orientation());
  state_.angular_velocity = delta.axis() * delta.angle() / dt;
}

void Vehicle::rest(const Eigen::Vector3d& position, const Eigen::Vector3d& surface_velocity) {
  state_.position = position;
  state_.velocity = surface_velocity;
  state_.acceleration.setZero();
  state_.thrust_accel.setZero();
  state_.roll = state_.pitch = 0.0;
  state_.yaw_rate = 0.0;
  state_.angular_velocity.setZero();
}

}  // namespace landing_sim
