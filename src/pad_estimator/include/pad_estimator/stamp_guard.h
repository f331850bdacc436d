// A copy of tag_servo's (and uwb_localizer's) stamp guard: issue 13 makes the three one.
// Admission of a sensor stamp into a time-ordered history (attitude, vehicle velocity).
// A message stamped far in the future (a driver's clock jump, a bad publisher) would sit
// at the end of the history and, in a history that drops samples older than its newest,
// silence the input until real time caught up with it. Stamps more than max_future_s
// ahead of now are therefore refused, and a history whose newest sample is that far ahead
// of now (the clock moved back: a bag looped, a simulator restarted) is reset instead of
// waited for. max_future_s must exceed how far a subscriber's simulated clock lags the
// messages (a loaded replay: 0.26 s measured) and stay far below a clock jump.
#pragma once

namespace pad_estimator {

enum class StampVerdict {
  kAccept,         // not in the future (the history keeps its samples in stamp order)
  kFuture,         // more than max_future_s ahead of now: refuse
  kClockWentBack,  // the history is ahead of now by more than max_future_s: reset it, then
                   // retry the stamp
};

// newest: the history's newest stamp (-inf when empty); now: the current ROS time (s).
// A non-finite stamp is kFuture (refused).
StampVerdict checkStamp(double stamp, double now, double newest, double max_future_s);
const char* name(StampVerdict v);

}  // namespace pad_estimator
