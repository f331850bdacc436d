#include "uwb_localizer/range_check.h"

#include <cmath>

namespace uwb_localizer {

const char* toString(RangeCheck check) {
  switch (check) {
    case RangeCheck::kOk:
      return "ok";
    case RangeCheck::kNotFinite:
      return "range not finite";
    case RangeCheck::kNegative:
      return "negative range";
    case RangeCheck::kTooLong:
      return "range beyond max_range";
    case RangeCheck::kBadStd:
      return "range_std not finite or negative";
  }
  return "unknown";
}

RangeCheck checkRange(double range, double range_std, double max_range) {
  if (!std::isfinite(range)) return RangeCheck::kNotFinite;
  if (range < 0.0) return RangeCheck::kNegative;
  if (range > max_range) return RangeCheck::kTooLong;
  if (!std::isfinite(range_std) || range_std < 0.0) return RangeCheck::kBadStd;
  return RangeCheck::kOk;
}

}  // namespace uwb_localizer
