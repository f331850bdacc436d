// Horizontal wind: the scenario's mean plus Gauss-Markov gusts per axis.
#pragma once

#include <Eigen/Core>
#include <random>

#include "landing_sim/random_streams.h"
#include "landing_sim/scenario.h"

namespace landing_sim {

class WindModel {
 public:
  WindModel(const WindConfig& config, std::uint64_t seed);
  // Advances the gusts by dt and returns the wind velocity (m/s, world ENU, z = 0).
  Eigen::Vector3d step(double dt);
  Eigen::Vector3d current() const;

 private:
  WindConfig config_;
  std::mt19937_64 rng_;
  GaussMarkov gust_x_;
  GaussMarkov gust_y_;
};

}  // namespace landing_sim
