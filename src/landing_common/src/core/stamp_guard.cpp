#include "landing_common/stamp_guard.h"

#include <cmath>

namespace landing_common {

StampVerdict checkStamp(double stamp, double now, double newest, double max_future_s,
                        StampOrder order) {
  if (!std::isfinite(stamp)) return StampVerdict::kInvalid;
  // A future stamp is refused before the clock check: it would not be taken after a reset.
  if (stamp > now + max_future_s) return StampVerdict::kFuture;
  if (newest > now + max_future_s) return StampVerdict::kClockWentBack;
  if (order == StampOrder::kIncreasing && stamp <= newest) return StampVerdict::kOutOfOrder;
  return StampVerdict::kAccept;
}

const char* name(StampVerdict v) {
  switch (v) {
    case StampVerdict::kAccept:
      return "accepted";
    case StampVerdict::kInvalid:
      return "not a finite stamp";
    case StampVerdict::kFuture:
      return "stamped in the future";
    case StampVerdict::kOutOfOrder:
      return "out of order";
    case StampVerdict::kClockWentBack:
      return "clock went back";
  }
  return "?";
}

}  // namespace landing_common
