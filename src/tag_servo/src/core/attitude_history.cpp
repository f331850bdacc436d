#include "tag_servo/attitude_history.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tag_servo/frames.h"

namespace tag_servo {

bool AttitudeHistory::add(double stamp, const Eigen::Quaterniond& q) {
  if (!std::isfinite(stamp) || !q.coeffs().allFinite() || q.norm() < 1e-6) return false;
  // Inserted in stamp order: a sample that arrives late (or one stamped a little ahead
  // that was let in) must not make the following ones "older than the newest".
  const auto at = std::lower_bound(samples_.begin(), samples_.end(), stamp,
                                   [](const auto& s, double x) { return s.first < x; });
  if (at != samples_.end() && at->first == stamp) return false;  // duplicate
  if (at == samples_.begin() && !samples_.empty() && stamp < samples_.back().first - span_s_) {
    return false;  // older than the span kept
  }
  samples_.emplace(at, stamp, q.normalized());
  const double newest = samples_.back().first;
  while (samples_.size() > 2 && samples_.front().first < newest - span_s_) samples_.pop_front();
  return true;
}

bool AttitudeHistory::attitudeAt(double t, Eigen::Quaterniond* q) const {
  if (samples_.empty() || !(t >= samples_.front().first) || t > samples_.back().first) {
    return false;
  }
  const auto hi = std::lower_bound(samples_.begin(), samples_.end(), t,
                                   [](const auto& s, double x) { return s.first < x; });
  if (hi->first == t) {
    *q = hi->second;
    return true;
  }
  const auto lo = hi - 1;  // exists: t > front
  if (hi->first - lo->first > max_gap_s_) return false;
  const double a = (t - lo->first) / (hi->first - lo->first);
  *q = lo->second.slerp(a, hi->second);  // Eigen's slerp takes the shorter arc
  return true;
}

bool AttitudeHistory::yawAt(double t, double* yaw) const {
  Eigen::Quaterniond q;
  if (!attitudeAt(t, &q)) return false;
  *yaw = yawOf(q);
  return true;
}

bool AttitudeHistory::latestYaw(double* yaw) const {
  if (samples_.empty()) return false;
  *yaw = yawOf(samples_.back().second);
  return true;
}

double AttitudeHistory::newest() const {
  return samples_.empty() ? -std::numeric_limits<double>::infinity() : samples_.back().first;
}

}  // namespace tag_servo
