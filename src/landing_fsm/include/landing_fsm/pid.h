// One axis of the paper's position PID (eq. 21-22) made flight-worthy:
// derivative on the measurement (no kick when the setpoint, e.g. the hover height,
// changes) through a first-order low-pass, conditional-integration anti-windup with
// an integral clamp, and an output limit.
#pragma once

#include "landing_fsm/params.h"

namespace landing_fsm {

class Pid {
 public:
  explicit Pid(const PidGains& gains = PidGains()) : gains_(gains) {}

  void setGains(const PidGains& gains);
  void reset();

  // u = Kp e + Ki sum(e dt) - Kd d(measurement)/dt, saturated to +-output_limit;
  // e = setpoint - measurement. `feedforward` is added before saturation so the
  // anti-windup sees the whole command. dt <= 0 or non-finite input keeps the state
  // and returns the last output.
  double update(double setpoint, double measurement, double dt, double feedforward = 0.0);

  double integralTerm() const { return integral_term_; }
  double derivativeTerm() const { return derivative_term_; }
  double output() const { return output_; }

 private:
  PidGains gains_;
  bool initialised_ = false;
  double last_measurement_ = 0.0;
  double integral_term_ = 0.0;  // Ki * integral, m/s
  double derivative_term_ = 0.0;
  double output_ = 0.0;
};

}  // namespace landing_fsm
