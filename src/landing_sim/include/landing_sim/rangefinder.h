// Downward rangefinder fixed to base_link (beam along body -z): distance to the pad
// top or the ground, Gaussian noise, no reading outside [min, max].
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <random>

#include "landing_sim/random_streams.h"
#include "landing_sim/scenario.h"
#include "landing_sim/world_surface.h"

namespace landing_sim {

class Rangefinder {
 public:
  Rangefinder(const AutopilotConfig& config, const WorldSurface& surface, std::uint64_t seed);
  std::optional<double> measure(const Eigen::Vector3d& position,
                                const Eigen::Quaterniond& orientation, const PadState& pad);
  double minRange() const { return config_.rangefinder_min; }
  double maxRange() const { return config_.rangefinder_max; }

 private:
  AutopilotConfig config_;
  WorldSurface surface_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace landing_sim
