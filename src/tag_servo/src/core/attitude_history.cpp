#include "tag_servo/attitude_history.h"

#include <algorithm>
#include <cmath>

#include "tag_servo/frames.h"

namespace tag_servo {

void AttitudeHistory::add(double stamp, const Eigen::Quaterniond& q) {
  if (!std::isfinite(stamp) || !q.coeffs().allFinite() || q.norm() < 1e-6) return;
  if (!samples_.empty() && stamp <= samples_.back().first) return;
  samples_.emplace_back(stamp, q.normalized());
  while (samples_.size() > 2 && samples_.front().first < stamp - span_s_) samples_.pop_front();
}

bool AttitudeHistory::attitudeAt(double t, Eigen::Quaterniond* q, double tolerance_s) const {
  if (samples_.empty() || t < samples_.front().first - tolerance_s ||
      t > samples_.back().first + tolerance_s) {
    return false;
  }
  if (t <= samples_.front().first) {
    *q = samples_.front().second;
  } else if (t >= samples_.back().first) {
    *q = samples_.back().second;
  } else {
    const auto hi = std::lower_bound(samples_.begin(), samples_.end(), t,
                                     [](const auto& s, double x) { return s.first < x; });
    const auto lo = hi - 1;
    const double a = (t - lo->first) / (hi->first - lo->first);
    *q = lo->second.slerp(a, hi->second);  // Eigen's slerp takes the shorter arc
  }
  return true;
}

bool AttitudeHistory::yawAt(double t, double* yaw, double tolerance_s) const {
  Eigen::Quaterniond q;
  if (!attitudeAt(t, &q, tolerance_s)) return false;
  *yaw = yawOf(q);
  return true;
}

bool AttitudeHistory::latestYaw(double* yaw) const {
  if (samples_.empty()) return false;
  *yaw = yawOf(samples_.back().second);
  return true;
}

}  // namespace tag_servo
