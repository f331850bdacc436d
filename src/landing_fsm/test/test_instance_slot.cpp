// InstanceSlot: one holder per name; a second acquire waits for the first to be
// released (the previous nodelet instance destroyed) or times out.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <thread>

#include "landing_fsm/ros/instance_slot.h"

namespace landing_fsm {
namespace {

TEST(InstanceSlot, OneHolderPerName) {
  auto first = std::make_unique<InstanceSlot>();
  double waited = -1.0;
  ASSERT_TRUE(first->acquire("/vehicle/landing_fsm", 1.0, &waited));
  EXPECT_EQ(waited, 0.0);
  // Another name is independent.
  InstanceSlot other;
  EXPECT_TRUE(other.acquire("/uav2/landing_fsm", 1.0, &waited));
  EXPECT_EQ(waited, 0.0);
  // The same name: refused after the timeout while the first holds it.
  InstanceSlot second;
  EXPECT_FALSE(second.acquire("/vehicle/landing_fsm", 0.05, &waited));
  EXPECT_GE(waited, 0.05);
  // Released by the first's destruction on another thread: acquired then.
  std::thread release([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // a destructor's work
    first.reset();
  });
  // (Usually after waiting; if this thread was descheduled past the release, at once.)
  EXPECT_TRUE(second.acquire("/vehicle/landing_fsm", 10.0, &waited));
  EXPECT_LT(waited, 10.0);
  release.join();
}

TEST(InstanceSlot, AnUnheldSlotReleasesNothing) {
  InstanceSlot held;
  double waited = 0.0;
  ASSERT_TRUE(held.acquire("/a/landing_fsm", 1.0, &waited));
  { InstanceSlot never_acquired; }
  InstanceSlot again;
  EXPECT_FALSE(again.acquire("/a/landing_fsm", 0.01, &waited));
}

}  // namespace
}  // namespace landing_fsm

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
