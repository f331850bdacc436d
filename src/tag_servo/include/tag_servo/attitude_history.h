// A short history of the vehicle's attitude (from the IMU), so that the heading at
// an image's capture time can be found when the image arrives late.
#pragma once

#include <Eigen/Geometry>
#include <deque>
#include <utility>

namespace tag_servo {

class AttitudeHistory {
 public:
  explicit AttitudeHistory(double span_s) : span_s_(span_s) {}

  // Samples must arrive in time order; older or non-finite ones are ignored.
  void add(double stamp, const Eigen::Quaterniond& q_world_body);
  // Yaw at t, interpolated (shortest way round); false when t is outside the
  // history (beyond its end by more than `tolerance_s`).
  bool yawAt(double t, double* yaw, double tolerance_s = 0.05) const;
  bool latestYaw(double* yaw) const;
  void clear() { samples_.clear(); }

 private:
  double span_s_;
  std::deque<std::pair<double, double>> samples_;  // (stamp, yaw)
};

}  // namespace tag_servo
