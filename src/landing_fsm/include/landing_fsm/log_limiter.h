// Bounds how often a message of one kind is logged: the first of every kind always,
// then at most one per `period_s`; the ones held back are counted (and reported with
// the next one that passes, and in the diagnostics). For everything logged per
// message or per service call, so a flood of calls cannot flood rosout.
// ROS-free and thread-safe (the service worker logs too); time is passed in.
#pragma once

#include <map>
#include <mutex>
#include <string>

namespace landing_fsm {

class LogLimiter {
 public:
  explicit LogLimiter(double period_s) : period_s_(period_s) {}

  // Whether a message of `kind` at time `now` (s) is to be logged. When true,
  // *suppressed (if given) is the number of this kind held back since the last one
  // logged. A clock that went back (simulated time restarted) opens the kind again.
  bool allow(const std::string& kind, double now, unsigned long* suppressed = nullptr);

  struct Counts {
    unsigned long total = 0;       // occurrences
    unsigned long suppressed = 0;  // of which not logged
  };
  std::map<std::string, Counts> counts() const;
  unsigned long totalSuppressed() const;

 private:
  struct Entry {
    Counts counts;
    double last_logged = 0.0;
    unsigned long pending = 0;  // held back since last_logged
  };
  double period_s_;
  mutable std::mutex mutex_;
  std::map<std::string, Entry> entries_;
};

}  // namespace landing_fsm
