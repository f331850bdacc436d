#include "uwb_localizer/stamp_guard.h"

#include <cmath>

namespace uwb_localizer {

StampVerdict checkStamp(double stamp, double now, double newest, double max_future_s) {
  if (!std::isfinite(stamp)) return StampVerdict::kOutOfOrder;
  if (stamp > now + max_future_s) return StampVerdict::kFuture;
  if (newest > now + max_future_s) return StampVerdict::kClockWentBack;
  if (stamp <= newest) return StampVerdict::kOutOfOrder;
  return StampVerdict::kAccept;
}

const char* toString(StampVerdict verdict) {
  switch (verdict) {
    case StampVerdict::kAccept:
      return "accepted";
    case StampVerdict::kFuture:
      return "stamped in the future";
    case StampVerdict::kOutOfOrder:
      return "out of order";
    case StampVerdict::kClockWentBack:
      return "clock went back";
  }
  return "unknown";
}

}  // namespace uwb_localizer
