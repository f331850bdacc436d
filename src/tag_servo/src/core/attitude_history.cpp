#include "tag_servo/attitude_history.h"

#include <algorithm>
#include <cmath>

#include "tag_servo/frames.h"

namespace tag_servo {

void AttitudeHistory::add(double stamp, const Eigen::Quaterniond& q) {
  if (!std::isfinite(stamp) || !q.coeffs().allFinite() || q.norm() < 1e-6) return;
  if (!samples_.empty() && stamp <= samples_.back().first) return;
  samples_.emplace_back(stamp, yawOf(q));
  while (samples_.size() > 2 && samples_.front().first < stamp - span_s_) samples_.pop_front();
}

bool AttitudeHistory::yawAt(double t, double* yaw, double tolerance_s) const {
  if (samples_.empty() || t < samples_.front().first - tolerance_s ||
      t > samples_.back().first + tolerance_s) {
    return false;
  }
  if (t <= samples_.front().first) {
    *yaw = samples_.front().second;
    return true;
  }
  if (t >= samples_.back().first) {
    *yaw = samples_.back().second;
    return true;
  }
  const auto hi = std::lower_bound(samples_.begin(), samples_.end(), t,
                                   [](const auto& s, double x) { return s.first < x; });
  const auto lo = hi - 1;
  const double a = (t - lo->first) / (hi->first - lo->first);
  const double d = std::remainder(hi->second - lo->second, 2.0 * M_PI);
  *yaw = std::remainder(lo->second + a * d, 2.0 * M_PI);
  return true;
}

bool AttitudeHistory::latestYaw(double* yaw) const {
  if (samples_.empty()) return false;
  *yaw = samples_.back().second;
  return true;
}

}  // namespace tag_servo
