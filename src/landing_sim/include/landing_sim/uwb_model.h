// UWB two-way ranging from one tag to the fixed anchors: Gaussian noise, a
// positive NLOS bias with some probability, random dropouts, plus the anchor
// dropouts and NLOS bursts of the scenario's faults.
#pragma once

#include <Eigen/Core>
#include <random>
#include <vector>

#include "landing_sim/scenario.h"

namespace landing_sim {

struct UwbRangeSample {
  std::size_t anchor = 0;  // index into uwb.anchors; id = anchorId(anchor)
  double range = 0.0;      // m
  bool nlos = false;       // carried an NLOS bias (random or from a fault)
};

// What the active faults do to the anchors at one instant.
struct UwbFaultState {
  std::vector<bool> anchor_down;   // per anchor
  std::vector<double> extra_bias;  // m, per anchor
};

class UwbModel {
 public:
  UwbModel(const UwbConfig& config, std::mt19937_64 rng);
  // One ranging epoch from a tag at `tag` (world); missing anchors are omitted.
  std::vector<UwbRangeSample> measure(const Eigen::Vector3d& tag, const UwbFaultState& faults);

 private:
  UwbConfig config_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

}  // namespace landing_sim
