#include "landing_sim/rangefinder.h"

namespace landing_sim {

Rangefinder::Rangefinder(const AutopilotConfig& config, const WorldSurface& surface,
                         std::uint64_t seed)
    : config_(config), surface_(surface), rng_(makeRng(seed, RngStream::kRangefinder)) {}

std::optional<double> Rangefinder::measure(const Eigen::Vector3d& position,
                                           const Eigen::Quaterniond& orientation,
                                           const PadState& pad) {
  const double noise = config_.rangefinder_std * normal_(rng_);
  const std::optional<double> d =
      surface_.rayDistance(position, orientation * -Eigen::Vector3d::UnitZ(), pad);
  if (!d) return std::nullopt;
  const double r = *d + noise;
  if (r < config_.rangefinder_min || r > config_.rangefinder_max) return std::nullopt;
  return r;
}

}  // namespace landing_sim
