// The surfaces the vehicle can touch: the ground (z = 0) and the pad's top, a
// square of platform.size centred on the pad frame at platform.height.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

#include "landing_sim/platform_motion.h"
#include "landing_sim/scenario.h"

namespace landing_sim {

class WorldSurface {
 public:
  explicit WorldSurface(const PlatformConfig& platform) : platform_(platform) {}

  bool onPad(const Eigen::Vector3d& world_point, const PadState& pad) const;
  double heightAt(const Eigen::Vector3d& world_point, const PadState& pad) const;
  // Distance along a ray from `origin` in direction `dir` (unit) to the first
  // surface, if the ray points downwards.
  std::optional<double> rayDistance(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                    const PadState& pad) const;

 private:
  PlatformConfig platform_;
};

}  // namespace landing_sim
