#include "landing_fsm/velocity_disturbance.h"

#include <algorithm>
#include <cmath>

namespace landing_fsm {

namespace {
// The command history kept beyond the dead time (s): a tick late under load must still
// find the setpoint that was in force.
constexpr double kHistoryMarginS = 1.0;
constexpr double kStampToleranceS = 1e-6;
// Largest Euler step of the complementary filter, in units of 1 / its crossover.
constexpr double kMaxStepOfCrossover = 0.1;
}  // namespace

void VelocityDisturbance::reset() {
  commands_.clear();
  model_.setZero();
  residual_filtered_.setZero();
  estimate_.setZero();
  accel_velocity_.setZero();
  accel_bias_.setZero();
  accel_estimate_.setZero();
  started_ = false;
  accel_started_ = false;
}

void VelocityDisturbance::addAcceleration(double dt, const Eigen::Vector2d& u_delayed,
                                          const Eigen::Vector2d& measured,
                                          const Eigen::Vector2d& acceleration, double tau,
                                          const Eigen::Vector2d& velocity_only) {
  if (!accel_started_) {
    accel_velocity_ = measured;
    accel_bias_.setZero();
    accel_estimate_ = velocity_only;
    accel_started_ = true;
    return;
  }
  // Second-order complementary filter, critically damped at w = 1 / crossover:
  // v_f' = a - b + 2 w (v - v_f), b' = -w^2 (v - v_f). Euler steps of at most 0.1 / w,
  // so that it stays stable for any tick and crossover (the inputs are held over the tick).
  const double w = 1.0 / config_.accel_crossover_s;
  const int steps = std::max(1, static_cast<int>(std::ceil(w * dt / kMaxStepOfCrossover)));
  const double h = dt / steps;
  for (int i = 0; i < steps; ++i) {
    const Eigen::Vector2d innovation = measured - accel_velocity_;
    accel_velocity_ += (acceleration - accel_bias_ + 2.0 * w * innovation) * h;
    accel_bias_ -= w * w * innovation * h;
  }
  // tau dv/dt + v = u(t - L) + d, with dv/dt measured.
  const Eigen::Vector2d raw = tau * (acceleration - accel_bias_) + accel_velocity_ - u_delayed;
  accel_estimate_ += (1.0 - std::exp(-dt / config_.accel_filter_tau_s)) * (raw - accel_estimate_);
}

Eigen::Vector2d VelocityDisturbance::commandAt(double t) const {
  Eigen::Vector2d u = commands_.front().second;
  for (const auto& c : commands_) {
    // The tolerance keeps a dead time of a whole number of ticks on its tick.
    if (c.first > t + kStampToleranceS) break;
    u = c.second;
  }
  return u;
}

void VelocityDisturbance::add(double now, const Eigen::Vector2d& command,
                              const Eigen::Vector2d& measured, double tau, double dead_time,
                              const std::optional<Eigen::Vector2d>& acceleration) {
  if (!(config_.filter_tau_s > 0.0) || !std::isfinite(now) || !command.allFinite() ||
      !measured.allFinite() || !(tau > 0.0) || !std::isfinite(tau) || !(dead_time >= 0.0) ||
      !std::isfinite(dead_time)) {
    return;
  }
  if (!started_) {
    // Start the model where the vehicle is: the residual (and d_hat) starts at zero.
    model_ = measured;
    residual_filtered_.setZero();
    estimate_.setZero();
    started_ = true;
  } else {
    if (!(now > last_)) return;
    const double dt = now - last_;
    // Exact discretisation of tau dv/dt = u(t - L) - v over the tick, with the setpoint
    // in force L before the tick's start held over it.
    const Eigen::Vector2d u = commandAt(last_ - dead_time);
    model_ = u + std::exp(-dt / tau) * (model_ - u);
    // The residual is the lag's response to the disturbance, tau dr/dt + r = d: the
    // disturbance is Q(s) (tau s + 1) r = r_f + tau dr_f/dt, dr_f/dt = (r - r_f) / T.
    const Eigen::Vector2d residual = measured - model_;
    residual_filtered_ +=
        (1.0 - std::exp(-dt / config_.filter_tau_s)) * (residual - residual_filtered_);
    const Eigen::Vector2d velocity_only =
        residual_filtered_ + (tau / config_.filter_tau_s) * (residual - residual_filtered_);
    if (config_.accel_filter_tau_s > 0.0 && config_.accel_crossover_s > 0.0 && acceleration &&
        acceleration->allFinite()) {
      // The setpoint in force L before now: tau v'(now) + v(now) = u(now - L) + d.
      addAcceleration(dt, commandAt(now - dead_time), measured, *acceleration, tau, velocity_only);
    } else {
      accel_started_ = false;
    }
    estimate_ = accel_started_ ? accel_estimate_ : velocity_only;
    const double norm = estimate_.norm();
    if (norm > config_.limit) estimate_ *= config_.limit / norm;
  }
  last_ = now;
  commands_.emplace_back(now, command);
  // Keep the newest setpoint at or before now - dead_time - margin, drop older ones.
  const double horizon = now - dead_time - kHistoryMarginS;
  while (commands_.size() > 1 && commands_[1].first <= horizon) commands_.pop_front();
}

}  // namespace landing_fsm
