#include "tag_servo/frames.h"

#include <cmath>

namespace tag_servo {

double rotationDistance(const vpHomogeneousMatrix& a, const vpHomogeneousMatrix& b) {
  const Eigen::Matrix3d d = toEigen(a).linear().transpose() * toEigen(b).linear();
  return Eigen::AngleAxisd(d).angle();
}

double translationDistance(const vpHomogeneousMatrix& a, const vpHomogeneousMatrix& b) {
  return (toEigen(a).translation() - toEigen(b).translation()).norm();
}

Eigen::Vector3d cameraToBody(const Eigen::Isometry3d& T_b_c, const Eigen::Vector3d& p_cam) {
  return T_b_c.linear() * p_cam + T_b_c.translation();
}

Eigen::Vector3d upInCamera(const Eigen::Isometry3d& T_level_cam) {
  return T_level_cam.linear().transpose() * Eigen::Vector3d::UnitZ();
}

}  // namespace tag_servo
