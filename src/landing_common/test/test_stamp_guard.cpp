// The stamp admission rule: future and non-finite stamps refused, out-of-order ones
// refused where the timeline takes each stamp once, and a timeline ahead of the clock
// reported as the clock going back (and reset by admitStamp). The +0.9 s-every-0.5 s
// stream that once blocked every real message is replayed.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "landing_common/stamp_guard.h"

namespace landing_common {
namespace {

constexpr double kNone = -std::numeric_limits<double>::infinity();
constexpr StampOrder kIncreasing = StampOrder::kIncreasing;

TEST(StampGuard, Verdicts) {
  const double mf = 0.25;
  EXPECT_EQ(checkStamp(100.0, 100.0, kNone, mf, kIncreasing), StampVerdict::kAccept);
  EXPECT_EQ(checkStamp(100.25, 100.0, kNone, mf, kIncreasing), StampVerdict::kAccept);  // limit
  EXPECT_EQ(checkStamp(100.26, 100.0, kNone, mf, kIncreasing), StampVerdict::kFuture);
  EXPECT_EQ(checkStamp(100.9, 100.0, 99.9, mf, kIncreasing), StampVerdict::kFuture);
  EXPECT_EQ(checkStamp(99.9, 100.0, 99.9, mf, kIncreasing), StampVerdict::kOutOfOrder);  // equal
  EXPECT_EQ(checkStamp(99.8, 100.0, 99.9, mf, kIncreasing), StampVerdict::kOutOfOrder);
  EXPECT_EQ(checkStamp(NAN, 100.0, 99.9, mf, kIncreasing), StampVerdict::kInvalid);
  EXPECT_EQ(checkStamp(INFINITY, 100.0, 99.9, mf), StampVerdict::kInvalid);
  // The newest accepted stamp 0.6 s ahead of now: the clock went back; after the reset
  // (newest = -inf) the same stamp is taken.
  EXPECT_EQ(checkStamp(99.45, 99.4, 100.0, mf, kIncreasing), StampVerdict::kClockWentBack);
  EXPECT_EQ(checkStamp(99.45, 99.4, kNone, mf, kIncreasing), StampVerdict::kAccept);
  // Ahead by no more than max_future_s: an ordinary out-of-order message, no reset.
  EXPECT_EQ(checkStamp(99.8, 99.8, 100.0, mf, kIncreasing), StampVerdict::kOutOfOrder);
  // A future stamp is refused before the clock check (it would not be taken after a reset).
  EXPECT_EQ(checkStamp(200.0, 99.4, 100.0, mf, kIncreasing), StampVerdict::kFuture);
  for (auto v : {StampVerdict::kAccept, StampVerdict::kInvalid, StampVerdict::kFuture,
                 StampVerdict::kOutOfOrder, StampVerdict::kClockWentBack}) {
    EXPECT_STRNE(name(v), "?");
  }
}

// A history that sorts its samples (attitude, velocity) takes an older stamp; the future
// and the clock going back are judged as in a timeline.
TEST(StampGuard, AnyOrderTakesOlderStamps) {
  const double mf = 0.5;
  EXPECT_EQ(checkStamp(99.0, 100.0, 99.9, mf), StampVerdict::kAccept);
  EXPECT_EQ(checkStamp(99.9, 100.0, 99.9, mf), StampVerdict::kAccept);
  EXPECT_EQ(checkStamp(100.6, 100.0, 99.9, mf), StampVerdict::kFuture);
  EXPECT_EQ(checkStamp(10.9, 10.5, 10.4, mf), StampVerdict::kAccept);  // a lagging clock
  EXPECT_EQ(checkStamp(10.0, 10.0, 100.0, mf), StampVerdict::kClockWentBack);
}

// admitStamp resets the timeline once on a clock that went back, then takes the stamp; it
// leaves it alone otherwise.
TEST(StampGuard, AdmitStampResetsATimelineAheadOfTheClock) {
  int resets = 0;
  const auto reset = [&resets] { ++resets; };
  EXPECT_EQ(admitStamp(10.0, 10.0, 100.0, 0.5, kIncreasing, reset), StampVerdict::kAccept);
  EXPECT_EQ(resets, 1);
  EXPECT_EQ(admitStamp(99.0, 100.0, 99.5, 0.5, kIncreasing, reset), StampVerdict::kOutOfOrder);
  EXPECT_EQ(admitStamp(101.0, 100.0, 99.5, 0.5, kIncreasing, reset), StampVerdict::kFuture);
  EXPECT_EQ(resets, 1);
}

// The reported bug: a message stamped now + 0.9 s every 0.5 s among real ones at 20 Hz.
// Every real message must be accepted, every future one refused.
TEST(StampGuard, FutureStampsDoNotBlockRealOnes) {
  double newest = kNone;
  int accepted = 0, future = 0;
  for (int k = 1; k <= 200; ++k) {
    const double now = 100.0 + 0.05 * k;
    if (k % 10 == 0) {
      const StampVerdict v = checkStamp(now + 0.9, now, newest, 0.25, kIncreasing);
      EXPECT_EQ(v, StampVerdict::kFuture) << "k " << k;
      future += v == StampVerdict::kFuture;
      if (v == StampVerdict::kAccept) newest = now + 0.9;
    }
    const StampVerdict v = checkStamp(now, now, newest, 0.25, kIncreasing);
    EXPECT_EQ(v, StampVerdict::kAccept) << "k " << k;
    if (v == StampVerdict::kAccept) {
      newest = now;
      ++accepted;
    }
  }
  EXPECT_EQ(accepted, 200);
  EXPECT_EQ(future, 20);
}

}  // namespace
}  // namespace landing_common
