#include "landing_geometry/frames.h"

#include <cmath>

namespace landing_geometry {

Eigen::Matrix3d rotationYawPitchRoll(double yaw, double pitch, double roll) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

double yawOf(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d x = q.normalized() * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

Eigen::Matrix3d yawRotation(double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Eigen::Quaterniond stabilizedInBody(const Eigen::Quaterniond& q_world_body) {
  const Eigen::Quaterniond q_world_stab(
      Eigen::AngleAxisd(yawOf(q_world_body), Eigen::Vector3d::UnitZ()));
  return (q_world_body.normalized().conjugate() * q_world_stab).normalized();
}

Eigen::Isometry3d mountInBase(const std::array<double, 3>& rpy_deg,
                              const std::array<double, 3>& xyz_m) {
  const double k = M_PI / 180.0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rotationYawPitchRoll(rpy_deg[2] * k, rpy_deg[1] * k, rpy_deg[0] * k);
  T.translation() = Eigen::Vector3d(xyz_m[0], xyz_m[1], xyz_m[2]);
  return T;
}

Eigen::Isometry3d downwardOpticalInCameraLink() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  // Columns: the optical x, y, z axes in camera_link.
  T.linear() << 0, -1, 0,  //
      -1, 0, 0,            //
      0, 0, -1;
  return T;
}

}  // namespace landing_geometry
