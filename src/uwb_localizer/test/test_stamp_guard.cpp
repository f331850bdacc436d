// The stamp admission rule (the same as tag_servo's stamp_guard): future stamps refused,
// out-of-order ones refused, and a timeline ahead of the clock reported as the clock going
// back. The +0.9 s-every-0.5 s stream that once blocked every real message is replayed.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "uwb_localizer/stamp_guard.h"

namespace uwb_localizer {
namespace {

constexpr double kNone = -std::numeric_limits<double>::infinity();

TEST(StampGuard, Verdicts) {
  const double mf = 0.25;
  EXPECT_EQ(checkStamp(100.0, 100.0, kNone, mf), StampVerdict::kAccept);
  EXPECT_EQ(checkStamp(100.25, 100.0, kNone, mf), StampVerdict::kAccept);  // at the limit
  EXPECT_EQ(checkStamp(100.26, 100.0, kNone, mf), StampVerdict::kFuture);
  EXPECT_EQ(checkStamp(100.9, 100.0, 99.9, mf), StampVerdict::kFuture);
  EXPECT_EQ(checkStamp(99.9, 100.0, 99.9, mf), StampVerdict::kOutOfOrder);  // equal
  EXPECT_EQ(checkStamp(99.8, 100.0, 99.9, mf), StampVerdict::kOutOfOrder);
  EXPECT_EQ(checkStamp(NAN, 100.0, 99.9, mf), StampVerdict::kOutOfOrder);
  EXPECT_EQ(checkStamp(INFINITY, 100.0, 99.9, mf), StampVerdict::kOutOfOrder);
  // The newest accepted stamp 0.6 s ahead of now: the clock went back; after the reset
  // (newest = -inf) the same stamp is taken.
  EXPECT_EQ(checkStamp(99.45, 99.4, 100.0, mf), StampVerdict::kClockWentBack);
  EXPECT_EQ(checkStamp(99.45, 99.4, kNone, mf), StampVerdict::kAccept);
  // Ahead by no more than max_future_s: an ordinary out-of-order message, no reset.
  EXPECT_EQ(checkStamp(99.8, 99.8, 100.0, mf), StampVerdict::kOutOfOrder);
  // A future stamp is refused before the clock check (it would not be taken after a reset).
  EXPECT_EQ(checkStamp(200.0, 99.4, 100.0, mf), StampVerdict::kFuture);
  for (auto v : {StampVerdict::kAccept, StampVerdict::kFuture, StampVerdict::kOutOfOrder,
                 StampVerdict::kClockWentBack}) {
    EXPECT_STRNE(toString(v), "unknown");
  }
}

// The reported bug: a message stamped now + 0.9 s every 0.5 s among real ones at 20 Hz.
// Every real message must be accepted, every future one refused.
TEST(StampGuard, FutureStampsDoNotBlockRealOnes) {
  double newest = kNone;
  int accepted = 0, future = 0;
  for (int k = 1; k <= 200; ++k) {
    const double now = 100.0 + 0.05 * k;
    if (k % 10 == 0) {
      const StampVerdict v = checkStamp(now + 0.9, now, newest, 0.25);
      EXPECT_EQ(v, StampVerdict::kFuture) << "k " << k;
      future += v == StampVerdict::kFuture;
      if (v == StampVerdict::kAccept) newest = now + 0.9;
    }
    const StampVerdict v = checkStamp(now, now, newest, 0.25);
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
}  // namespace uwb_localizer

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
