#include "uwb_localizer/constant_velocity_smoother.h"

#include <Eigen/Cholesky>

namespace uwb_localizer {

ConstantVelocitySmoother::ConstantVelocitySmoother(const SmootherOptions& options)
    : options_(options) {}

bool ConstantVelocitySmoother::update(double t, const Eigen::Vector3d& position,
                                      const Eigen::Matrix3d& covariance) {
  if (initialized_ && !(t > t_)) return false;
  if (!initialized_ || t - t_ > options_.reset_timeout) {
    x_.head<3>() = position;
    x_.tail<3>().setZero();
    P_.setZero();
    P_.topLeftCorner<3, 3>() = covariance;
    P_.bottomRightCorner<3, 3>() =
        Eigen::Matrix3d::Identity() * options_.initial_velocity_std * options_.initial_velocity_std;
    t_ = t;
    initialized_ = true;
    return true;
  }
  const double dt = t - t_;
  t_ = t;
  // Predict: p += v dt; white acceleration noise gives the usual (dt^3/3, dt^2/2, dt) blocks.
  Eigen::Matrix<double, 6, 6> F = Eigen::Matrix<double, 6, 6>::Identity();
  F.topRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * dt;
  const double q = options_.acceleration_std * options_.acceleration_std;
  Eigen::Matrix<double, 6, 6> Q = Eigen::Matrix<double, 6, 6>::Zero();
  Q.topLeftCorner<3, 3>() = Eigen::Matrix3d::Identity() * q * dt * dt * dt / 3.0;
  Q.topRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * q * dt * dt / 2.0;
  Q.bottomLeftCorner<3, 3>() = Q.topRightCorner<3, 3>();
  Q.bottomRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * q * dt;
  x_ = F * x_;
  P_ = F * P_ * F.transpose() + Q;
  // Update with the fix as a direct position measurement (H = [I 0]).
  const Eigen::Matrix3d S = P_.topLeftCorner<3, 3>() + covariance;
  const Eigen::Matrix<double, 6, 3> K =
      P_.leftCols<3>() * S.ldlt().solve(Eigen::Matrix3d::Identity());
  x_ += K * (position - x_.head<3>());
  Eigen::Matrix<double, 6, 6> I_KH = Eigen::Matrix<double, 6, 6>::Identity();
  I_KH.leftCols<3>() -= K;
  // Joseph form keeps P symmetric positive definite.
  P_ = I_KH * P_ * I_KH.transpose() + K * covariance * K.transpose();
  return true;
}

}  // namespace uwb_localizer
