// Online identification of the vehicle's horizontal velocity response: how the
// autopilot's measured velocity follows the velocity setpoints the state machine sends,
// as a first-order lag with dead time,
//
//     v(t) -> u(t - dead_time) with time constant tau:  tau dv/dt = u(t - d) - v(t).
//
// The landing controller leads the pad by tau + dead_time (the velocity it feeds
// forward is the one the pad will have when the vehicle has responded), so a vehicle
// whose autopilot answers in 0.9 s (PX4 through mavros) is led by 0.9 s, not by a value
// tuned for one simulator. Output-error fit on a grid of (tau, dead_time): the response
// is simulated from the sent setpoints and compared with the measured velocity, which
// keeps the fit unbiased by the measurement noise (an equation-error fit on differenced
// velocities is biased towards a fast response by it). A constant offset per axis
// (steady wind the autopilot has not yet rejected) is removed before comparing.
#pragma once

#include <Eigen/Core>
#include <deque>
#include <vector>

namespace landing_fsm {

struct VelocityResponseConfig {
  double window_s = 12.0;                // s of samples fitted
  double min_span_s = 6.0;               // s the window must span before a fit is tried
  double min_command_std = 0.15;         // m/s, excitation: std of the setpoints over the window
  double tau_min = 0.05, tau_max = 2.5;  // s, grid of the fit
  double tau_step = 0.05;                // s
  double dead_time_max = 0.5;            // s
  double dead_time_step = 1.0 / 30.0;    // s
  double refit_period_s = 1.0;           // s between fits
  // The fit is accepted when it explains at least this share of the measured
  // velocity's variance (a hovering vehicle in gusts explains nothing).
  double min_explained = 0.8;
};

struct VelocityResponseEstimate {
  bool valid = false;      // identified from enough excitation
  double tau = 0.0;        // s
  double dead_time = 0.0;  // s
  double explained = 0.0;  // share of the velocity variance the model explains
  double stamp = 0.0;      // s, time of the fit
};

class VelocityResponse {
 public:
  explicit VelocityResponse(const VelocityResponseConfig& config = VelocityResponseConfig())
      : config_(config) {}

  // One control tick: the setpoint sent at `now` (held until the next tick) and the
  // measured velocity (both horizontal, the same axes). Non-increasing stamps and
  // non-finite values are ignored. Refits every refit_period_s.
  void add(double now, const Eigen::Vector2d& command, const Eigen::Vector2d& measured);
  // Forget the samples (a gap in the stream: the vehicle was not ours); the last
  // valid estimate is kept, it describes the same vehicle.
  void clearSamples() { samples_.clear(); }

  const VelocityResponseEstimate& estimate() const { return estimate_; }

 private:
  struct Sample {
    double t;
    Eigen::Vector2d u, v;
  };
  void fit(double now);
  // Sum of squared (offset-free) errors of the simulated response with dead time
  // `dead` and the lag's per-tick decay exp(-dt_k / tau) in decay[k].
  double outputError(const std::vector<double>& decay, double dead) const;

  VelocityResponseConfig config_;
  std::deque<Sample> samples_;
  VelocityResponseEstimate estimate_;
  double last_fit_ = -1e9;
};

}  // namespace landing_fsm
