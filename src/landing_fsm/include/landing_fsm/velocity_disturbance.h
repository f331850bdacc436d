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
//
// With the IMU's acceleration the derivative is measured instead of taken: at each
// tick
//
//     d = tau (a - b) + v - u(t - L),
//
// a the accelerometer's horizontal specific force in ENU (what the vehicle's attitude
// and its drag make it do: the gust's push included), b its bias (an attitude error of
// theta reads g theta, 0.09 m/s^2 at 0.5 deg) and v the velocity. v and b come from a
// complementary filter of the velocity estimate and the accelerometer (second order:
// the velocity below 1 / accel_crossover_s, the accelerometer above it, a constant bias
// removed), so neither the velocity's noise nor the bias reaches d at the tick rate.
// Then Q(s) of accel_filter_tau_s only smooths the accelerometer, so it can be a third
// of T: the estimate follows a gust after L + 0.1 s instead of L + 0.3 s. In the gtest's
// gusts (0.9 m/s, 2 s correlation, the simulator's vehicle) the RMS position error
// falls from 5.8 to 3.5 cm at tau 0.9 s, from 1.9 to 1.3 cm at tau 0.3 s. As with the
// velocity alone, the estimate holds what the model misses of the vehicle's response
// too: the observer makes the vehicle answer as the identified model does.
// Without a fresh acceleration the velocity-only observer above is used.
#pragma once

#include <Eigen/Core>
#include <deque>
#include <optional>

namespace landing_fsm {

struct VelocityDisturbanceConfig {
  double filter_tau_s = 0.3;  // s, T of Q(s); 0 disables the observer
  double limit = 0.5;         // m/s, |d_hat| bound (the autopilot rejects steady wind itself)
  // s, T of Q(s) on the accelerometer's estimate; 0 ignores the acceleration.
  double accel_filter_tau_s = 0.1;
  // s, 1 / crossover of the velocity-accelerometer complementary filter (> 0).
  double accel_crossover_s = 1.0;
};

class VelocityDisturbance {
 public:
  explicit VelocityDisturbance(const VelocityDisturbanceConfig& config = {}) : config_(config) {}
  // New settings keep the model and the estimate (a reconfigure in flight).
  void setConfig(const VelocityDisturbanceConfig& config) { config_ = config; }

  // One control tick: the setpoint sent at `now` (held until the next tick), the
  // measured velocity at `now`, the measured horizontal acceleration (ENU specific force,
  // m/s^2; empty when the IMU is stale) and the response model (tau > 0, dead_time >= 0).
  // Non-increasing stamps and non-finite values are ignored (a non-finite acceleration
  // as an empty one).
  void add(double now, const Eigen::Vector2d& command, const Eigen::Vector2d& measured, double tau,
           double dead_time, const std::optional<Eigen::Vector2d>& acceleration = std::nullopt);
  // A gap (the vehicle was not flying our setpoints): the estimate and the model restart.
  void reset();

  // m/s, the velocity the vehicle makes on top of its modelled response (zero when
  // the observer is disabled or has not started).
  const Eigen::Vector2d& estimate() const { return estimate_; }
  // Whether estimate() came from the accelerometer on the last tick.
  bool fromAcceleration() const { return accel_started_; }
  // m/s^2, the accelerometer bias the complementary filter removes.
  const Eigen::Vector2d& accelerationBias() const { return accel_bias_; }

 private:
  // The setpoint in force at time t (the last one sent at or before it).
  Eigen::Vector2d commandAt(double t) const;

  VelocityDisturbanceConfig config_;
  std::deque<std::pair<double, Eigen::Vector2d>> commands_;      // (stamp, setpoint), oldest first
  Eigen::Vector2d model_ = Eigen::Vector2d::Zero();              // modelled response, m/s
  Eigen::Vector2d residual_filtered_ = Eigen::Vector2d::Zero();  // Q(s) r, m/s
  // The accelerometer's observer, started from `velocity_only` (this tick's velocity-only
  // estimate, so that switching sources does not jump).
  void addAcceleration(double dt, const Eigen::Vector2d& u_delayed, const Eigen::Vector2d& measured,
                       const Eigen::Vector2d& acceleration, double tau,
                       const Eigen::Vector2d& velocity_only);

  Eigen::Vector2d estimate_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d accel_velocity_ = Eigen::Vector2d::Zero();  // complementary velocity, m/s
  Eigen::Vector2d accel_bias_ = Eigen::Vector2d::Zero();      // m/s^2
  Eigen::Vector2d accel_estimate_ = Eigen::Vector2d::Zero();  // Q(s) d, m/s
  double last_ = 0.0;
  bool started_ = false;
  // The accelerometer's observer runs: the acceleration was fresh on every tick since it
  // started (a tick without one stops it).
  bool accel_started_ = false;
};

}  // namespace landing_fsm
