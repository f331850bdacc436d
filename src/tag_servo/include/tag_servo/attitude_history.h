// A short history of the vehicle's attitude (from the IMU), so that the attitude at
// an image's capture time can be found when the image arrives late (eq. 9-10 need
// roll and pitch at the capture, the level frame the heading).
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
  // Attitude (world <- body) at t, slerp between samples; false when t is outside the
  // history (before it, or beyond its end by more than `tolerance_s`, then held).
  bool attitudeAt(double t, Eigen::Quaterniond* q, double tolerance_s = 0.05) const;
  // Yaw (rad) of attitudeAt(t).
  bool yawAt(double t, double* yaw, double tolerance_s = 0.05) const;
  bool latestYaw(double* yaw) const;
  void clear() { samples_.clear(); }

 private:
  double span_s_;
  std::deque<std::pair<double, Eigen::Quaterniond>> samples_;
};

}  // namespace tag_servo
