// Velocity of a noisy position track by least squares over a sliding time window:
// the slope of a line fit. Differencing 10 Hz UWB fixes with 0.1 m noise gives
// ~1.4 m/s of noise; a 2 s window brings it to ~0.04 m/s.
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
  // Zero until the window holds at least 3 samples spanning half of it.
  Eigen::Vector2d velocity() const;

 private:
  double window_s_;
  std::deque<std::pair<double, Eigen::Vector2d>> samples_;
};

}  // namespace landing_fsm
