// Trajectory of the moving landing pad. The pad frame has its origin at the centre
// of the pad's top surface, z up, x along the direction of travel (for a circle the
// pad turns with its path, as a pad on a vehicle does; for a sine the sway is
// lateral and the pad keeps the base heading, as a ship's deck sways).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "landing_sim/scenario.h"

namespace landing_sim {

struct PadState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, world, pad frame origin
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // m/s, world
  double yaw = 0.0;                                    // rad
  double yaw_rate = 0.0;                               // rad/s
  Eigen::Isometry3d worldFromPad() const;
  // A world point expressed in the pad frame.
  Eigen::Vector3d toPad(const Eigen::Vector3d& world_point) const;
};

class PlatformMotion {
 public:
  explicit PlatformMotion(const PlatformConfig& config);
  PadState at(double t) const;

 private:
  PlatformConfig config_;
};

}  // namespace landing_sim
