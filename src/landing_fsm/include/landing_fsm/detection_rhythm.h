// Whether the camera still sees the tag, from the rhythm of the detections themselves.
// tag_servo keeps publishing its prediction for a second after the last detection
// (LandingTarget.visible), so a target can be fresh while nothing has been seen for most
// of that second. What the state machine does on an error differs between the two: an
// error it measures is worth a pause to correct, an error it predicts is not (every
// second of the pause is another second of extrapolation). A detection is new when its
// capture time (stamp - age) advances; the tag counts as seen while the next one is due:
// within kSeenIntervals of the usual interval between detections (their median, so a
// gap does not stretch it), whatever the camera's rate and latency.
#pragma once

#include <deque>

namespace landing_fsm {

class DetectionRhythm {
 public:
  // Detections due within this many usual intervals: one missed frame is still "seen".
  static constexpr double kSeenIntervals = 2.5;
  // Intervals whose median is the usual one.
  static constexpr int kIntervals = 9;

  // On every tick with a target: `capture` is the capture time of its newest fused
  // detection (stamp - detection age), `now` the tick's time. A `now` before the last
  // arrival (the clock went back) starts afresh.
  void add(double now, double capture);
  // A new detection arrived within kSeenIntervals usual intervals of `now`. Until two have
  // arrived (no interval known yet), within `fallback_s`.
  bool seen(double now, double fallback_s) const;
  // s, the median interval between new detections; 0 until one is known.
  double interval() const { return interval_; }
  void reset();

 private:
  double capture_ = 0.0;  // of the newest detection
  double arrival_ = 0.0;  // tick at which it arrived
  bool any_ = false;
  std::deque<double> intervals_;
  double interval_ = 0.0;  // their median, 0 while there are none
};

}  // namespace landing_fsm
