#include "landing_fsm/log_limiter.h"

namespace landing_fsm {

bool LogLimiter::allow(const std::string& kind, double now, unsigned long* suppressed) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto inserted = entries_.emplace(kind, Entry());
  Entry& e = inserted.first->second;
  ++e.counts.total;
  const bool first = inserted.second;
  if (!first && now >= e.last_logged && now - e.last_logged < period_s_) {
    ++e.counts.suppressed;
    ++e.pending;
    return false;
  }
  if (suppressed) *suppressed = e.pending;
  e.pending = 0;
  e.last_logged = now;
  return true;
}

std::map<std::string, LogLimiter::Counts> LogLimiter::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::map<std::string, Counts> out;
  for (const auto& e : entries_) out[e.first] = e.second.counts;
  return out;
}

unsigned long LogLimiter::totalSuppressed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  unsigned long n = 0;
  for (const auto& e : entries_) n += e.second.counts.suppressed;
  return n;
}

}  // namespace landing_fsm
