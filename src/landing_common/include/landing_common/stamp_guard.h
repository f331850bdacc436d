// Admission of a message stamp into a node's timeline: tag_servo's attitude history,
// pad_estimator's vehicle velocity, uwb_localizer's range epochs. A message stamped far in
// the future (a driver's clock jump, a bad publisher) would sit at the end of a timeline
// and make every later, correct message look old until real time caught up with it (a
// +0.9 s stamp every 0.5 s once blocked every real UWB message). Stamps more than
// max_future_s ahead of now are therefore refused, and a timeline whose newest stamp is
// that far ahead of now (the clock moved back: a bag looped, a simulator restarted) is
// reset instead of waited for. max_future_s must exceed how far a subscriber's simulated
// clock lags the messages (a loaded replay: 0.26 s measured) and stay far below a jump.
#pragma once

#include <limits>

namespace landing_common {

enum class StampVerdict {
  kAccept,         // not in the future (and, kIncreasing, newer than the newest)
  kInvalid,        // not a finite stamp: refuse
  kFuture,         // more than max_future_s ahead of now: refuse
  kOutOfOrder,     // kIncreasing only: not newer than the newest accepted stamp: refuse
  kClockWentBack,  // the timeline is ahead of now by more than max_future_s: reset it, then
                   // judge the stamp again against an empty one (admitStamp does both)
};

// kAnyOrder: a history that keeps its samples in stamp order whatever order they come in
// (interpolated attitude and velocity). kIncreasing: a timeline that takes each stamp once,
// in order (UWB epochs).
enum class StampOrder { kAnyOrder, kIncreasing };

// stamp, now (the current ROS time) and newest (the timeline's newest stamp, -inf when
// empty) in s.
StampVerdict checkStamp(double stamp, double now, double newest, double max_future_s,
                        StampOrder order = StampOrder::kAnyOrder);

// checkStamp, and on kClockWentBack reset() (the caller's timeline forgets its samples)
// and the stamp judged again against an empty timeline.
template <typename Reset>
StampVerdict admitStamp(double stamp, double now, double newest, double max_future_s,
                        StampOrder order, Reset reset) {
  StampVerdict v = checkStamp(stamp, now, newest, max_future_s, order);
  if (v != StampVerdict::kClockWentBack) return v;
  reset();
  return checkStamp(stamp, now, -std::numeric_limits<double>::infinity(), max_future_s, order);
}

// A few words for a log line ("stamped in the future", ...).
const char* name(StampVerdict v);

}  // namespace landing_common
