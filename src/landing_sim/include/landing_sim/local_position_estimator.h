// The autopilot's local position and velocity as an optical-flow estimator gives
// them: a horizontal velocity bias that wanders (Gauss-Markov, drift_std over
// drift_tau_s) and integrates into a slowly drifting position, plus white velocity
// noise. Height is taken as exact (the rangefinder / barometer keep it bounded).
// Expressed in `map`: ENU axes, origin at the vehicle's start position.
#pragma once

#include <Eigen/Core>
#include <random>

#include "landing_sim/random_streams.h"
#include "landing_sim/scenario.h"

namespace landing_sim {

class LocalPositionEstimator {
 public:
  LocalPositionEstimator(const AutopilotConfig& config, const Eigen::Vector3d& map_origin,
                         std::uint64_t seed);
  void step(double dt, const Eigen::Vector3d& true_position, const Eigen::Vector3d& true_velocity);

  Eigen::Vector3d position() const { return position_; }  // m, map
  Eigen::Vector3d velocity() const { return velocity_; }  // m/s, map
  Eigen::Vector3d velocityBias() const;                   // estimate minus truth (no white part)
  Eigen::Vector3d mapOrigin() const { return origin_; }
  // An estimator reset: the local position jumps by `offset` (m, map) and stays offset.
  void jump(const Eigen::Vector3d& offset) { drift_ += offset; }

 private:
  AutopilotConfig config_;
  Eigen::Vector3d origin_;
  std::mt19937_64 drift_rng_;
  std::mt19937_64 noise_rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  GaussMarkov bias_x_;
  GaussMarkov bias_y_;
  Eigen::Vector3d drift_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
};

}  // namespace landing_sim
