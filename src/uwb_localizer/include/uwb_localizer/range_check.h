// Screening of raw ranges before they reach a solver: a range the solver should never see
// is named here, so that the ROS layer can say why it was dropped.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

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

// A bounded account of the ranges dropped from one message, for logs and diagnostics: the
// count per reason and the first few distinct anchor ids with their ranges (each id cut
// short, non-printable bytes replaced), so that a message with any number of ranges, or ids
// of any length, still gives one short line (at most kMaxSummaryLength characters).
class DroppedRanges {
 public:
  static constexpr size_t kMaxReasons = 8;       // distinct reasons listed; more are counted
  static constexpr size_t kMaxIdsPerReason = 3;  // example ids listed per reason
  static constexpr size_t kMaxIdLength = 16;     // characters of an id shown
  static constexpr size_t kMaxSummaryLength = 600;

  void clear();
  // `reason` must outlive this object (a string literal, e.g. toString(RangeCheck)).
  void add(const char* reason, const std::string& anchor_id, double range);
  size_t count() const { return total_; }
  bool empty() const { return total_ == 0; }
  // e.g. "10000 unknown anchor id ('Z0' 12.1 m, 'Z1' 9.4 m, 'Z2' 3 m, +9997 more); 1 range
  // not finite ('A3' nan m)"; empty when nothing was dropped.
  std::string summary() const;

 private:
  struct Reason {
    const char* text = nullptr;
    size_t count = 0;
    std::vector<std::pair<std::string, double>> examples;  // printable ids, ranges
  };
  std::vector<Reason> reasons_;
  size_t total_ = 0;
  size_t unlisted_ = 0;  // of reasons beyond kMaxReasons
};

// `id` with bytes outside printable ASCII replaced by '?', cut to max_length characters
// (then ending in "...").
std::string printableId(const std::string& id, size_t max_length);

}  // namespace uwb_localizer
