#include "landing_fsm/velocity_response.h"

#include <cmath>
#include <limits>

namespace landing_fsm {

void VelocityResponse::add(double now, const Eigen::Vector2d& command,
                           const Eigen::Vector2d& measured) {
  if (!std::isfinite(now) || !command.allFinite() || !measured.allFinite()) return;
  if (!samples_.empty() && now <= samples_.back().t) return;
  samples_.push_back({now, command, measured});
  while (!samples_.empty() && samples_.front().t < now - config_.window_s) samples_.pop_front();
  if (now - last_fit_ >= config_.refit_period_s) {
    last_fit_ = now;
    fit(now);
  }
}

double VelocityResponse::outputError(const std::vector<double>& decay, double dead) const {
  // Simulate each axis from the measured initial velocity, the setpoint applied with
  // the dead time (the setpoint in force at t - dead: a zero-order hold), and the exact
  // discretisation of the lag over each tick's own interval (decay[k]).
  const std::size_t n = samples_.size();
  Eigen::Vector2d sim = samples_.front().v;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero(), sum_sq = Eigen::Vector2d::Zero();
  std::size_t held = 0;  // index of the setpoint in force at t - dead
  for (std::size_t k = 1; k < n; ++k) {
    const double t0 = samples_[k - 1].t;
    while (held + 1 < n && samples_[held + 1].t <= t0 - dead) ++held;
    const Eigen::Vector2d u = samples_[held].t <= t0 - dead ? samples_[held].u : samples_.front().u;
    const double a = decay[k];
    sim = a * sim + (1.0 - a) * u;
    const Eigen::Vector2d e = samples_[k].v - sim;
    sum += e;
    sum_sq += e.cwiseProduct(e);
  }
  const double m = static_cast<double>(n - 1);
  return (sum_sq - sum.cwiseProduct(sum) / m).sum();
}

void VelocityResponse::fit(double now) {
  if (samples_.size() < 10 || samples_.back().t - samples_.front().t < config_.min_span_s) return;
  // Excitation: a vehicle hovering on constant setpoints tells nothing about its lag.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero(), sq = Eigen::Vector2d::Zero();
  for (const Sample& s : samples_) {
    mean += s.u;
    sq += s.u.cwiseProduct(s.u);
  }
  const double n = static_cast<double>(samples_.size());
  const double command_var = (sq / n - mean.cwiseProduct(mean) / (n * n)).sum();
  if (!(command_var >= config_.min_command_std * config_.min_command_std)) return;

  // The measured velocity's variance (over samples 1..n-1, as the errors) does not
  // depend on the model; the decay per tick depends on tau only.
  const std::size_t count = samples_.size();
  Eigen::Vector2d v_sum = Eigen::Vector2d::Zero(), v_sq = Eigen::Vector2d::Zero();
  for (std::size_t k = 1; k < count; ++k) {
    v_sum += samples_[k].v;
    v_sq += samples_[k].v.cwiseProduct(samples_[k].v);
  }
  const double variance = (v_sq - v_sum.cwiseProduct(v_sum) / static_cast<double>(count - 1)).sum();

  double best = std::numeric_limits<double>::infinity(), best_tau = 0.0, best_dead = 0.0;
  std::vector<double> decay(count, 0.0);
  for (double tau = config_.tau_min; tau <= config_.tau_max + 1e-9; tau += config_.tau_step) {
    for (std::size_t k = 1; k < count; ++k) {
      decay[k] = std::exp(-(samples_[k].t - samples_[k - 1].t) / tau);
    }
    for (double dead = 0.0; dead <= config_.dead_time_max + 1e-9; dead += config_.dead_time_step) {
      const double error = outputError(decay, dead);
      // Ties keep the smaller dead time, then the smaller tau, as before.
      if (error < best ||
          (error == best && (dead < best_dead || (dead == best_dead && tau < best_tau)))) {
        best = error;
        best_tau = tau;
        best_dead = dead;
      }
    }
  }
  const double explained = variance > 0.0 ? 1.0 - best / variance : 0.0;
  if (!(explained >= config_.min_explained)) return;
  estimate_.valid = true;
  estimate_.tau = best_tau;
  estimate_.dead_time = best_dead;
  estimate_.explained = explained;
  estimate_.stamp = now;
}

}  // namespace landing_fsm
