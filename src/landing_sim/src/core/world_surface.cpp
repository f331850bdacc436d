#include "landing_sim/world_surface.h"

#include <cmath>

namespace landing_sim {

bool WorldSurface::onPad(const Eigen::Vector3d& world_point, const PadState& pad) const {
  const Eigen::Vector3d p = pad.toPad(world_point);
  return std::abs(p.x()) <= 0.5 * platform_.size && std::abs(p.y()) <= 0.5 * platform_.size;
}

double WorldSurface::heightAt(const Eigen::Vector3d& world_point, const PadState& pad) const {
  return onPad(world_point, pad) ? pad.position.z() : 0.0;
}

std::optional<double> WorldSurface::rayDistance(const Eigen::Vector3d& origin,
                                                const Eigen::Vector3d& dir,
                                                const PadState& pad) const {
  if (dir.z() >= -1e-6) return std::nullopt;
  if (pad.position.z() > 0.0 && origin.z() > pad.position.z()) {
    const double d = (pad.position.z() - origin.z()) / dir.z();
    if (onPad(origin + d * dir, pad)) return d;
  }
  if (origin.z() <= 0.0) return std::nullopt;
  return -origin.z() / dir.z();
}

}  // namespace landing_sim
