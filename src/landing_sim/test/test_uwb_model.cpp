// UWB range model statistics over many epochs: noise mean and std, NLOS rate and
// bias, dropout rate, fault effects, determinism per seed.
#include <gtest/gtest.h>

#include <cmath>

#include "landing_sim/fault_schedule.h"
#include "landing_sim/random_streams.h"
#include "landing_sim/uwb_model.h"

namespace landing_sim {
namespace {

constexpr int kEpochs = 20000;
const Eigen::Vector3d kTag(1.0, -2.0, 3.0);

UwbConfig config() {
  UwbConfig c;
  c.range_std = 0.10;
  return c;
}

struct Stats {
  double mean = 0.0, std = 0.0, nlos_rate = 0.0, present_rate = 0.0;
};

// Error statistics of anchor `a` over kEpochs epochs.
Stats collect(UwbModel& m, std::size_t a, const UwbFaultState& f, double true_range) {
  double sum = 0.0, sum2 = 0.0;
  int n = 0, nlos = 0;
  for (int k = 0; k < kEpochs; ++k) {
    for (const UwbRangeSample& s : m.measure(kTag, f)) {
      if (s.anchor != a) continue;
      const double e = s.range - true_range;
      sum += e;
      sum2 += e * e;
      ++n;
      nlos += s.nlos;
    }
  }
  Stats st;
  st.mean = sum / n;
  st.std = std::sqrt(sum2 / n - st.mean * st.mean);
  st.nlos_rate = static_cast<double>(nlos) / n;
  st.present_rate = static_cast<double>(n) / kEpochs;
  return st;
}

TEST(UwbModel, GaussianNoiseHasTheConfiguredStd) {
  const UwbConfig c = config();
  UwbModel m(c, makeRng(7, RngStream::kUwbVehicleTag));
  const Stats s = collect(m, 2, UwbFaultState{}, (c.anchors[2] - kTag).norm());
  // 4 standard errors of the mean (0.1 / sqrt(20000) = 7e-4) and of the std.
  EXPECT_NEAR(s.mean, 0.0, 3e-3);
  EXPECT_NEAR(s.std, 0.10, 3e-3);
  EXPECT_DOUBLE_EQ(s.present_rate, 1.0);
  EXPECT_DOUBLE_EQ(s.nlos_rate, 0.0);
}

TEST(UwbModel, NlosRateAndBias) {
  UwbConfig c = config();
  c.nlos_prob = 0.2;
  c.nlos_bias = 0.5;
  UwbModel m(c, makeRng(8, RngStream::kUwbVehicleTag));
  const Stats s = collect(m, 0, UwbFaultState{}, (c.anchors[0] - kTag).norm());
  // Binomial std of the rate: sqrt(0.2 * 0.8 / 20000) = 2.8e-3.
  EXPECT_NEAR(s.nlos_rate, 0.2, 0.012);
  EXPECT_NEAR(s.mean, 0.2 * 0.5, 0.01);
  // Mixture variance: sigma^2 + p (1 - p) bias^2.
  EXPECT_NEAR(s.std, std::sqrt(0.01 + 0.16 * 0.25), 0.005);
}

TEST(UwbModel, DropoutRate) {
  UwbConfig c = config();
  c.dropout_prob = 0.3;
  UwbModel m(c, makeRng(9, RngStream::kUwbVehicleTag));
  const Stats s = collect(m, 5, UwbFaultState{}, (c.anchors[5] - kTag).norm());
  EXPECT_NEAR(s.present_rate, 0.7, 0.013);
  EXPECT_NEAR(s.mean, 0.0, 4e-3);
}

TEST(UwbModel, FaultsDropAnchorsAndAddBias) {
  const UwbConfig c = config();
  Fault drop;
  drop.kind = FaultKind::kUwbAnchorDropout;
  drop.at_s = 1.0;
  drop.duration_s = 2.0;
  drop.anchors = {1};
  Fault burst;
  burst.kind = FaultKind::kNlosBurst;
  burst.at_s = 2.0;
  burst.duration_s = 1.0;
  burst.anchors = {3};
  burst.bias = 1.2;
  const FaultSchedule faults({drop, burst}, c.anchors.size());
  UwbModel m(c, makeRng(10, RngStream::kUwbVehicleTag));

  EXPECT_EQ(m.measure(kTag, faults.uwb(0.5)).size(), 6u);
  const auto during = m.measure(kTag, faults.uwb(1.5));
  ASSERT_EQ(during.size(), 5u);
  for (const auto& s : during) EXPECT_NE(s.anchor, 1u);
  const Stats biased = collect(m, 3, faults.uwb(2.5), (c.anchors[3] - kTag).norm());
  EXPECT_NEAR(biased.mean, 1.2, 3e-3);
  EXPECT_DOUBLE_EQ(biased.nlos_rate, 1.0);
  EXPECT_EQ(m.measure(kTag, faults.uwb(3.0)).size(), 6u);  // both over
}

TEST(UwbModel, SameSeedSameRanges) {
  UwbModel a(config(), makeRng(11, RngStream::kUwbPadTag));
  UwbModel b(config(), makeRng(11, RngStream::kUwbPadTag));
  UwbModel c(config(), makeRng(12, RngStream::kUwbPadTag));
  const auto ra = a.measure(kTag, {}), rb = b.measure(kTag, {}), rc = c.measure(kTag, {});
  for (std::size_t i = 0; i < ra.size(); ++i) {
    EXPECT_DOUBLE_EQ(ra[i].range, rb[i].range);
    EXPECT_NE(ra[i].range, rc[i].range);
  }
}

}  // namespace
}  // namespace landing_sim
