#include <gtest/gtest.h>

#include <cmath>

#include "landing_fsm/detection_rhythm.h"

using landing_fsm::DetectionRhythm;

namespace {

// A 10 Hz camera with 0.3 s of latency, watched by a 50 Hz loop: every fifth tick brings
// a new detection (captured 0.3 s before it arrives), the others the same one again.
struct Camera {
  DetectionRhythm rhythm;
  double now = 0.0;
  double capture = -0.3;
  void run(double seconds, bool detecting) {
    for (int k = 0; k < static_cast<int>(std::lround(seconds / 0.02)); ++k) {
      now += 0.02;
      if (detecting && k % 5 == 4) capture = now - 0.3;
      rhythm.add(now, capture);
    }
  }
};

}  // namespace

TEST(DetectionRhythm, SeenWhileTheNextDetectionIsDueWhateverTheLatency) {
  Camera c;
  EXPECT_FALSE(c.rhythm.seen(c.now, 0.5));  // nothing yet
  c.run(2.0, true);
  EXPECT_NEAR(c.rhythm.interval(), 0.1, 1e-9);
  EXPECT_TRUE(c.rhythm.seen(c.now, 0.5));
  // The camera stops: still seen for 2.5 intervals (one frame missed is not blind) ...
  c.run(0.2, false);
  EXPECT_TRUE(c.rhythm.seen(c.now, 0.5));
  // ... not after them, although the same detection (0.3 s old on arrival) keeps coming.
  c.run(0.1, false);
  EXPECT_FALSE(c.rhythm.seen(c.now, 0.5));
  // Back after a 1 s gap: seen at once, and the gap does not stretch the usual interval.
  c.run(0.8, false);
  c.run(0.1, true);
  EXPECT_TRUE(c.rhythm.seen(c.now, 0.5));
  EXPECT_NEAR(c.rhythm.interval(), 0.1, 1e-9);
}

TEST(DetectionRhythm, BeforeAnIntervalIsKnownTheFallbackDecides) {
  DetectionRhythm r;
  r.add(1.0, 0.7);
  EXPECT_DOUBLE_EQ(r.interval(), 0.0);
  EXPECT_TRUE(r.seen(1.4, 0.5));
  EXPECT_FALSE(r.seen(1.6, 0.5));
}

TEST(DetectionRhythm, OldRepeatedAndNonFiniteCapturesAreNotNew) {
  DetectionRhythm r;
  r.add(1.0, 0.7);
  r.add(1.1, 0.8);
  r.add(1.2, 0.75);  // older than the newest: a replayed or reordered message
  r.add(1.3, std::nan(""));
  r.add(std::nan(""), 0.9);
  EXPECT_NEAR(r.interval(), 0.1, 1e-9);
  EXPECT_TRUE(r.seen(1.3, 0.5));
  EXPECT_FALSE(r.seen(1.4, 0.5));  // 2.5 x 0.1 s after the arrival at 1.1 s
  r.reset();
  EXPECT_FALSE(r.seen(1.1, 0.5));
}

TEST(DetectionRhythm, AClockThatGoesBackStartsAfresh) {
  DetectionRhythm r;
  r.add(100.0, 99.7);
  r.add(100.1, 99.8);
  // A bag replayed from its start: the captures are older than any seen, yet new.
  r.add(10.0, 9.7);
  EXPECT_DOUBLE_EQ(r.interval(), 0.0);  // the old timeline's interval is forgotten
  EXPECT_TRUE(r.seen(10.2, 0.5));
  r.add(10.1, 9.8);
  EXPECT_NEAR(r.interval(), 0.1, 1e-9);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
