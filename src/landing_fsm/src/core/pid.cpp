#include "landing_fsm/pid.h"

#include <algorithm>
#include <cmath>

namespace landing_fsm {

namespace {
double clampAbs(double value, double limit) { return std::clamp(value, -limit, limit); }
}  // namespace

void Pid::setGains(const PidGains& gains) {
  gains_ = gains;
  integral_term_ = clampAbs(integral_term_, gains_.integral_limit);
}

void Pid::reset() {
  initialised_ = false;
  integral_term_ = 0.0;
  derivative_term_ = 0.0;
  output_ = 0.0;
}

double Pid::update(double setpoint, double measurement, double dt, double feedforward) {
  if (!(dt > 0.0) || !std::isfinite(dt) || !std::isfinite(setpoint) ||
      !std::isfinite(measurement) || !std::isfinite(feedforward)) {
    return output_;
  }
  const double error = setpoint - measurement;  // eq. 20 with p_b = 0

  // Derivative on the measurement, low-passed: the discrete difference of eq. 22
  // amplifies the 8 Hz vision steps, and a setpoint step must not kick the output.
  if (initialised_) {
    const double raw = -gains_.kd * (measurement - last_measurement_) / dt;
    const double alpha = gains_.d_filter_tau > 0.0 ? dt / (gains_.d_filter_tau + dt) : 1.0;
    derivative_term_ += alpha * (raw - derivative_term_);
  }
  last_measurement_ = measurement;
  initialised_ = true;

  const double proportional = gains_.kp * error;
  const double unsaturated_without_i = proportional + derivative_term_ + feedforward;

  // Conditional integration: integrate only while the output is not saturated in
  // the direction the integral would push it (classic anti-windup), then clamp.
  const double candidate = integral_term_ + gains_.ki * error * dt;
  const double trial = unsaturated_without_i + candidate;
  const bool saturating = std::abs(trial) > gains_.output_limit && trial * error > 0.0;
  const bool in_zone = std::abs(error) <= gains_.integral_zone;
  if (!saturating && in_zone) integral_term_ = clampAbs(candidate, gains_.integral_limit);

  output_ = clampAbs(unsaturated_without_i + integral_term_, gains_.output_limit);
  return output_;
}

}  // namespace landing_fsm
