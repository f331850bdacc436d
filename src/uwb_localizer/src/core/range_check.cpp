#include "uwb_localizer/range_check.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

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

std::string printableId(const std::string& id, size_t max_length) {
  const bool cut = id.size() > max_length;
  std::string out = id.substr(0, max_length);
  for (char& c : out) {
    if (c < 0x20 || c > 0x7e) c = '?';
  }
  return cut ? out + "..." : out;
}

void DroppedRanges::clear() {
  reasons_.clear();
  total_ = 0;
  unlisted_ = 0;
}

void DroppedRanges::add(const char* reason, const std::string& anchor_id, double range) {
  ++total_;
  auto it = std::find_if(reasons_.begin(), reasons_.end(), [reason](const Reason& r) {
    return r.text == reason || std::strcmp(r.text, reason) == 0;
  });
  if (it == reasons_.end()) {
    if (reasons_.size() >= kMaxReasons) {
      ++unlisted_;
      return;
    }
    reasons_.emplace_back();
    it = reasons_.end() - 1;
    it->text = reason;
  }
  ++it->count;
  if (it->examples.size() >= kMaxIdsPerReason) return;
  std::string id = printableId(anchor_id, kMaxIdLength);
  const bool seen = std::any_of(it->examples.begin(), it->examples.end(),
                                [&id](const auto& e) { return e.first == id; });
  if (!seen) it->examples.emplace_back(std::move(id), range);
}

std::string DroppedRanges::summary() const {
  std::ostringstream s;
  for (size_t i = 0; i < reasons_.size(); ++i) {
    const Reason& r = reasons_[i];
    s << (i ? "; " : "") << r.count << " " << r.text << " (";
    for (size_t k = 0; k < r.examples.size(); ++k) {
      s << (k ? ", " : "") << "'" << r.examples[k].first << "' " << r.examples[k].second << " m";
    }
    if (r.count > r.examples.size()) s << ", +" << r.count - r.examples.size() << " more";
    s << ")";
  }
  if (unlisted_ > 0) s << (reasons_.empty() ? "" : "; ") << unlisted_ << " for other reasons";
  std::string out = s.str();
  if (out.size() > kMaxSummaryLength) out = out.substr(0, kMaxSummaryLength - 3) + "...";
  return out;
}

}  // namespace uwb_localizer
