// Admission of a message stamp into the node's timeline. The rule is the one of
// tag_servo/stamp_guard.h (kept identical; the packages do not depend on each other): a
// single message stamped far in the future would make every later, correct message look
// out of order until real time caught up with it, so stamps more than max_future_s ahead
// of now are refused; and a timeline whose newest stamp is that far ahead of now (the
// clock moved back: a bag looped, a simulator restarted) is reset instead of waited for.
#pragma once

namespace uwb_localizer {

enum class StampVerdict {
  kAccept,         // newer than the newest accepted stamp and not in the future
  kFuture,         // more than max_future_s ahead of now: refuse
  kOutOfOrder,     // not newer than the newest accepted stamp (or not finite): refuse
  kClockWentBack,  // the newest accepted stamp is ahead of now by more than max_future_s:
                   // reset the timeline, then retry the stamp with newest = -inf
};

// stamp, now, newest in s; newest = -inf when nothing was accepted yet.
StampVerdict checkStamp(double stamp, double now, double newest, double max_future_s);
const char* toString(StampVerdict verdict);

}  // namespace uwb_localizer
