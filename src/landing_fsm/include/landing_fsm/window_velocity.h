// Velocity of a noisy position track by least squares over a sliding time window:
// the slope of a line fit, or of a parabola at the newest sample. Differencing 10 Hz UWB fixes with
// 0.1 m noise gives ~1.4 m/s of noise; a 2 s window brings it to ~0.04 m/s.
#pragma once

#include <Eigen/Core>
#include <deque>
#include <utility>

namespace landing_fsm {

class WindowVelocity {
 public:
  explicit WindowVelocity(double window_s = 2.0) : window_s_(window_s) {}
  void reset() { samples_.clear(); }
  // Adds a sample; samples not newer than the last one are ignored.
  void add(double stamp, const Eigen::Vector2d& position);
  // Zero until the window holds at least 3 samples spanning half of it. The line's slope
  // is the velocity at the window's mean time, half a window back.
  Eigen::Vector2d velocity() const;
  // The velocity at the newest sample: the slope there of a parabola fitted over the
  // window (at least 5 samples spanning half of it; else velocity()). A pad that turns
  // moves its velocity in the half window the line lags by: on a 3 m circle at 1.75 m/s
  // the line's velocity points 32 deg behind, 0.97 m/s off, and a pursuit fed it trails
  // the pad by 2.7 m (random_044 of eval-random seed 1). The price is noise: with 10 Hz
  // fixes over 2 s, 4x the line's (0.16 against 0.04 m/s at 0.1 m fix noise).
  Eigen::Vector2d velocityNow() const;

 private:
  double window_s_;
  std::deque<std::pair<double, Eigen::Vector2d>> samples_;
};

}  // namespace landing_fsm
