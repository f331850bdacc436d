// Velocity-disturbance observer on the vehicle's velocity response.
//
// The autopilot follows a velocity setpoint u as the first-order lag with dead time L
// that VelocityResponse identifies, plus what it does not reject: a gust its own wind
// estimate has not caught up with yet, a drag it mis-models. Written at the lag's input,
//
//     tau dv/dt + v = u(t - L) + d,
//
// d moves the vehicle at u + d, and the position loop sees it only once it has become a
// position error (d / kp in steady state: 0.1 m/s of gust is 8 cm with kp 1.2). The
// observer runs the model on the setpoints actually sent; the measured velocity's
// departure from it, r, is the lag's response to d alone, so
//
//     d_hat = Q(s) (tau s + 1) r,   Q(s) = 1 / (T s + 1),
//
// and the state machine subtracts d_hat from the law's command while it tracks the pad
// (classic disturbance observer: Ohnishi 1987; Chen et al., IEEE TIE 63(2), 2016).
// Taking the estimate off at the lag's input cancels d after L + T, not after the lag's
// tau as an output correction would. With an exact model r holds no u, so the observer
// adds no loop around the position controller; T bounds what a wrong model and the
// velocity noise (amplified by tau / T at high frequency) feed back.
#pragma once

#include <Eigen/Core>
#include <deque>

namespace landing_fsm {

struct VelocityDisturbanceConfig {
  double filter_tau_s = 0.3;  // s, T of Q(s); 0 disables the observer
  double limit = 0.5;         // m/s, |d_hat| bound (the autopilot rejects steady wind itself)
};

class VelocityDisturbance {
 public:
  explicit VelocityDisturbance(const VelocityDisturbanceConfig& config = {}) : config_(config) {}
  // New settings keep the model and the estimate (a reconfigure in flight).
  void setConfig(const VelocityDisturbanceConfig& config) { config_ = config; }

  // One control tick: the setpoint sent at `now` (held until the next tick), the
  // measured velocity at `now` and the response model (tau > 0, dead_time >= 0).
  // Non-increasing stamps and non-finite values are ignored.
  void add(double now, const Eigen::Vector2d& command, const Eigen::Vector2d& measured, double tau,
           double dead_time);
  // A gap (the vehicle was not flying our setpoints): the estimate and the model restart.
  void reset();

  // m/s, the velocity the vehicle makes on top of its modelled response (zero when
  // the observer is disabled or has not started).
  const Eigen::Vector2d& estimate() const { return estimate_; }

 private:
  // The setpoint in force at time t (the last one sent at or before it).
  Eigen::Vector2d commandAt(double t) const;

  VelocityDisturbanceConfig config_;
  std::deque<std::pair<double, Eigen::Vector2d>> commands_;      // (stamp, setpoint), oldest first
  Eigen::Vector2d model_ = Eigen::Vector2d::Zero();              // modelled response, m/s
  Eigen::Vector2d residual_filtered_ = Eigen::Vector2d::Zero();  // Q(s) r, m/s
  Eigen::Vector2d estimate_ = Eigen::Vector2d::Zero();
  double last_ = 0.0;
  bool started_ = false;
};

}  // namespace landing_fsm
