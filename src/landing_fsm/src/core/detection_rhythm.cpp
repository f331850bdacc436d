#include "landing_fsm/detection_rhythm.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace landing_fsm {

void DetectionRhythm::add(double now, double capture) {
  if (!std::isfinite(now) || !std::isfinite(capture)) return;
  // The clock went back (a bag replayed from its start, a simulator restarted): what was
  // measured belongs to another timeline, and its captures would never be "newer" again.
  if (any_ && now < arrival_) reset();
  if (any_ && !(capture > capture_)) return;  // the same detection, or an older one
  if (any_ && now > arrival_) {
    intervals_.push_back(now - arrival_);
    if (static_cast<int>(intervals_.size()) > kIntervals) intervals_.pop_front();
    // The median changes only here, once per detection; seen() asks on every tick.
    std::vector<double> sorted(intervals_.begin(), intervals_.end());
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    interval_ = sorted[sorted.size() / 2];
  }
  any_ = true;
  capture_ = capture;
  arrival_ = now;
}

bool DetectionRhythm::seen(double now, double fallback_s) const {
  if (!any_) return false;
  const double window = interval_ > 0.0 ? kSeenIntervals * interval_ : fallback_s;
  return now - arrival_ <= window;
}

void DetectionRhythm::reset() {
  any_ = false;
  capture_ = arrival_ = interval_ = 0.0;
  intervals_.clear();
}

}  // namespace landing_fsm
