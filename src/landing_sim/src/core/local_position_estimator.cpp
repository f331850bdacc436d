#include "landing_sim/local_position_estimator.h"

namespace landing_sim {

LocalPositionEstimator::LocalPositionEstimator(const AutopilotConfig& config,
                                               const Eigen::Vector3d& map_origin,
                                               std::uint64_t seed)
    : config_(config),
      origin_(map_origin),
      drift_rng_(makeRng(seed, RngStream::kDrift)),
      noise_rng_(makeRng(seed, RngStream::kVelocityNoise)),
      bias_x_(config.drift_std, config.drift_tau_s),
      bias_y_(config.drift_std, config.drift_tau_s) {}

Eigen::Vector3d LocalPositionEstimator::velocityBias() const {
  return {bias_x_.value(), bias_y_.value(), 0.0};
}

void LocalPositionEstimator::step(double dt, const Eigen::Vector3d& true_position,
                                  const Eigen::Vector3d& true_velocity) {
  if (config_.drift_std > 0.0) {
    bias_x_.step(dt, drift_rng_);
    bias_y_.step(dt, drift_rng_);
  }
  drift_ += velocityBias() * dt;
  position_ = true_position - origin_ + drift_;
  velocity_ = true_velocity + velocityBias();
  if (config_.velocity_noise_std > 0.0) {
    velocity_.x() += config_.velocity_noise_std * normal_(noise_rng_);
    velocity_.y() += config_.velocity_noise_std * normal_(noise_rng_);
    velocity_.z() += config_.velocity_noise_std * normal_(noise_rng_);
  }
}

}  // namespace landing_sim
