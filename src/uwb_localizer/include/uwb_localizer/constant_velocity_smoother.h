// Optional smoothing of successive fixes: a Kalman filter with a constant-velocity model
// (state [p v], white-noise acceleration), measurement = the fix with its covariance.
#pragma once

#include <Eigen/Core>

namespace uwb_localizer {

struct SmootherOptions {
  double acceleration_std = 1.0;      // m/s^2, 1-sigma of the unmodelled acceleration
  double reset_timeout = 1.0;         // s: a gap longer than this restarts the filter
  double initial_velocity_std = 2.0;  // m/s
};

class ConstantVelocitySmoother {
 public:
  explicit ConstantVelocitySmoother(const SmootherOptions& options = SmootherOptions());

  // Fuses a fix taken at time `t` (s). Returns false, leaving the state untouched, for a
  // time that is not after the previous one.
  bool update(double t, const Eigen::Vector3d& position, const Eigen::Matrix3d& covariance);

  void reset() { initialized_ = false; }
  bool initialized() const { return initialized_; }
  Eigen::Vector3d position() const { return x_.head<3>(); }
  Eigen::Vector3d velocity() const { return x_.tail<3>(); }
  Eigen::Matrix3d positionCovariance() const { return P_.topLeftCorner<3, 3>(); }

 private:
  SmootherOptions options_;
  bool initialized_ = false;
  double t_ = 0.0;
  Eigen::Matrix<double, 6, 1> x_ = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 6> P_ = Eigen::Matrix<double, 6, 6>::Identity();
};

}  // namespace uwb_localizer
