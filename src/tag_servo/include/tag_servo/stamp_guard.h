// Admission of a sensor stamp into a time-ordered history (attitude, vehicle velocity).
// A history drops samples older than its newest one, so a single message stamped far in
// the future (a driver's clock jump, a bad publisher) would silence the input until real
// time caught up with it. Stamps more than max_future_s ahead of now are therefore
// refused, and a history whose newest sample is that far ahead of now (the clock moved
// back: a bag looped, a simulator restarted) is reset instead of waited for.
#pragma once

namespace tag_servo {

enum class StampVerdict {
  kAccept,         // newer than the history's newest sample and not in the future
  kFuture,         // more than max_future_s ahead of now: refuse
  kOutOfOrder,     // not newer than the newest sample: refuse
  kClockWentBack,  // the history is ahead of now by more than max_future_s: reset it, then
                   // retry the stamp
};

// newest: the history's newest stamp (-inf when empty); now: the current ROS time (s).
StampVerdict checkStamp(double stamp, double now, double newest, double max_future_s);
const char* name(StampVerdict v);

}  // namespace tag_servo
