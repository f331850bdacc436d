// LogLimiter: the first message of every kind is logged, then one per period; the
// rest are counted and reported with the next one that passes.
#include <gtest/gtest.h>

#include "landing_fsm/log_limiter.h"

namespace landing_fsm {
namespace {

TEST(LogLimiter, FirstOfEveryKindThenOnePerPeriod) {
  LogLimiter logs(2.0);
  unsigned long suppressed = 99;
  EXPECT_TRUE(logs.allow("start accepted", 100.0, &suppressed));
  EXPECT_EQ(suppressed, 0u);
  // A different kind at the same instant is still visible.
  EXPECT_TRUE(logs.allow("start refused", 100.0));
  EXPECT_TRUE(logs.allow("abort accepted", 100.0));
  // 100 calls per second for 1.99 s: none of them logged.
  int logged = 0;
  for (int k = 1; k < 200; ++k) logged += logs.allow("start accepted", 100.0 + k * 0.01) ? 1 : 0;
  EXPECT_EQ(logged, 0);
  // The next one after the period passes, with the count of those held back.
  EXPECT_TRUE(logs.allow("start accepted", 102.0, &suppressed));
  EXPECT_EQ(suppressed, 199u);
  EXPECT_FALSE(logs.allow("start accepted", 103.0));
  EXPECT_TRUE(logs.allow("start accepted", 104.5, &suppressed));
  EXPECT_EQ(suppressed, 1u);

  const auto counts = logs.counts();
  EXPECT_EQ(counts.at("start accepted").total, 203u);
  EXPECT_EQ(counts.at("start accepted").suppressed, 200u);
  EXPECT_EQ(counts.at("start refused").total, 1u);
  EXPECT_EQ(counts.at("start refused").suppressed, 0u);
  EXPECT_EQ(logs.totalSuppressed(), 200u);
}

TEST(LogLimiter, AClockThatWentBackOpensTheKindAgain) {
  LogLimiter logs(2.0);
  EXPECT_TRUE(logs.allow("transition", 50.0));
  EXPECT_FALSE(logs.allow("transition", 51.0));
  EXPECT_TRUE(logs.allow("transition", 10.0));  // simulated time restarted
  EXPECT_FALSE(logs.allow("transition", 11.0));
}

TEST(LogLimiter, BeforeTheClockStartsOnlyTheFirstPasses) {
  LogLimiter logs(2.0);  // simulated time not started: now = 0 for every call
  EXPECT_TRUE(logs.allow("start refused", 0.0));
  for (int k = 0; k < 100; ++k) EXPECT_FALSE(logs.allow("start refused", 0.0));
}

}  // namespace
}  // namespace landing_fsm

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
