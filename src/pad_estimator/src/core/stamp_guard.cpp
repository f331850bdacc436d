#include "pad_estimator/stamp_guard.h"

#include <cmath>

namespace pad_estimator {

StampVerdict checkStamp(double stamp, double now, double newest, double max_future_s) {
  if (!std::isfinite(stamp) || stamp > now + max_future_s) return StampVerdict::kFuture;
  if (newest > now + max_future_s) return StampVerdict::kClockWentBack;
  return StampVerdict::kAccept;
}

const char* name(StampVerdict v) {
  switch (v) {
    case StampVerdict::kAccept:
      return "accepted";
    case StampVerdict::kFuture:
      return "stamped in the future";
    case StampVerdict::kClockWentBack:
      return "clock went back";
  }
  return "?";
}

}  // namespace pad_estimator
