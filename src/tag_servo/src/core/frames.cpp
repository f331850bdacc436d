#include "tag_servo/frames.h"

#include <cmath>

namespace tag_servo {

Eigen::Isometry3d toEigen(const vpHomogeneousMatrix& m) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) t.matrix()(r, c) = m[r][c];
  }
  return t;
}

vpHomogeneousMatrix toVisp(const Eigen::Isometry3d& t) {
  vpHomogeneousMatrix m;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) m[r][c] = t.matrix()(r, c);
  }
  return m;
}

double rotationDistance(const vpHomogeneousMatrix& a, const vpHomogeneousMatrix& b) {
  const Eigen::Matrix3d d = toEigen(a).linear().transpose() * toEigen(b).linear();
  return Eigen::AngleAxisd(d).angle();
}

double translationDistance(const vpHomogeneousMatrix& a, const vpHomogeneousMatrix& b) {
  return (toEigen(a).translation() - toEigen(b).translation()).norm();
}

Eigen::Matrix3d rotationYawPitchRoll(double yaw, double pitch, double roll) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

double yawOf(const Eigen::Quaterniond& q) {
  // Heading of the body x axis projected on the horizontal plane.
  const Eigen::Vector3d x = q.normalized() * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

Eigen::Quaterniond stabilizedInBody(const Eigen::Quaterniond& q_world_body) {
  const Eigen::Quaterniond q_world_stab(
      Eigen::AngleAxisd(yawOf(q_world_body), Eigen::Vector3d::UnitZ()));
  return (q_world_body.normalized().conjugate() * q_world_stab).normalized();
}

Eigen::Vector3d cameraToBody(const Eigen::Isometry3d& T_b_c, const Eigen::Vector3d& p_cam) {
  return T_b_c.linear() * p_cam + T_b_c.translation();
}

Eigen::Vector3d upInCamera(const Eigen::Isometry3d& T_level_cam) {
  return T_level_cam.linear().transpose() * Eigen::Vector3d::UnitZ();
}

Eigen::Matrix3d yawRotation(double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace tag_servo
