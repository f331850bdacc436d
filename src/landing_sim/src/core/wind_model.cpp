#include "landing_sim/wind_model.h"

namespace landing_sim {

WindModel::WindModel(const WindConfig& config, std::uint64_t seed)
    : config_(config),
      rng_(makeRng(seed, RngStream::kWind)),
      gust_x_(config.gust_std, config.gust_tau_s),
      gust_y_(config.gust_std, config.gust_tau_s) {}

Eigen::Vector3d WindModel::step(double dt) {
  if (config_.gust_std > 0.0) {
    gust_x_.step(dt, rng_);
    gust_y_.step(dt, rng_);
  }
  return current();
}

Eigen::Vector3d WindModel::current() const {
  return {config_.mean.x() + gust_x_.value(), config_.mean.y() + gust_y_.value(), 0.0};
}

}  // namespace landing_sim
