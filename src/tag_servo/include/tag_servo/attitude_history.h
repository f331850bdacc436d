// A short history of the vehicle's attitude (from the IMU), so that the attitude at
// an image's capture time can be found when the image arrives late (eq. 9-10 need
// roll and pitch at the capture, the level frame the heading).
//
// The attitude at t is only known between two samples that bracket t: an image whose
// capture is newer than the newest IMU sample must wait for the next one (the caller
// decides how long) instead of being rotated with an attitude that happened to be the
// newest when it arrived - that made a detection depend on callback timing.
#pragma once

#include <Eigen/Geometry>
#include <deque>
#include <utility>

namespace tag_servo {

class AttitudeHistory {
 public:
  // span_s: how far back samples are kept; max_gap_s: the longest interval between two
  // samples that is still interpolated (a longer one is an IMU dropout).
  explicit AttitudeHistory(double span_s, double max_gap_s = 0.05)
      : span_s_(span_s), max_gap_s_(max_gap_s) {}

  // Samples are kept in stamp order whatever order they arrive in; duplicate stamps,
  // non-finite values and samples older than the kept span are ignored (returns false).
  bool add(double stamp, const Eigen::Quaterniond& q_world_body);
  // Attitude (world <- body) at t, slerp between the two samples around t (or the sample
  // at t); false when t is before the oldest or after the newest sample, or when the
  // samples around it are more than max_gap_s apart.
  bool attitudeAt(double t, Eigen::Quaterniond* q) const;
  // Yaw (rad) of attitudeAt(t).
  bool yawAt(double t, double* yaw) const;
  bool latestYaw(double* yaw) const;
  // Stamp of the newest sample; -inf when empty.
  double newest() const;
  void clear() { samples_.clear(); }

 private:
  double span_s_;
  double max_gap_s_;
  std::deque<std::pair<double, Eigen::Quaterniond>> samples_;
};

}  // namespace tag_servo
