#include "landing_sim/uwb_model.h"

#include <algorithm>

namespace landing_sim {

UwbModel::UwbModel(const UwbConfig& config, std::mt19937_64 rng)
    : config_(config), rng_(std::move(rng)) {}

std::vector<UwbRangeSample> UwbModel::measure(const Eigen::Vector3d& tag,
                                              const UwbFaultState& faults) {
  std::vector<UwbRangeSample> out;
  out.reserve(config_.anchors.size());
  for (std::size_t i = 0; i < config_.anchors.size(); ++i) {
    // Draw every random number of this anchor whatever happens, so that a fault on
    // one anchor does not shift the noise of the others.
    const double u_drop = uniform_(rng_);
    const double u_nlos = uniform_(rng_);
    const double n = noise_(rng_);
    const bool down = i < faults.anchor_down.size() && faults.anchor_down[i];
    if (down || u_drop < config_.dropout_prob) continue;
    UwbRangeSample s;
    s.anchor = i;
    s.range = (config_.anchors[i] - tag).norm() + config_.range_std * n;
    if (u_nlos < config_.nlos_prob) {
      s.range += config_.nlos_bias;
      s.nlos = true;
    }
    if (i < faults.extra_bias.size() && faults.extra_bias[i] > 0.0) {
      s.range += faults.extra_bias[i];
      s.nlos = true;
    }
    s.range = std::max(0.0, s.range);
    out.push_back(s);
  }
  return out;
}

}  // namespace landing_sim
