// Screening of raw ranges before they reach a solver: a range the solver should never see
// is named here, so that the ROS layer can say why it was dropped.
#pragma once

namespace uwb_localizer {

enum class RangeCheck {
  kOk,
  kNotFinite,  // range is NaN or infinite
  kNegative,   // range < 0
  kTooLong,    // range > max_range
  kBadStd,     // range_std NaN, infinite or negative
};

const char* toString(RangeCheck check);

// `range_std` 0 means "use the default"; `max_range` in metres.
RangeCheck checkRange(double range, double range_std, double max_range);

}  // namespace uwb_localizer
