#include "tag_servo/level_measurement.h"

#include <cmath>

#include "tag_servo/frames.h"

namespace tag_servo {

LevelPadPose levelMeasurement(double stamp, const Eigen::Isometry3d& T_level_cam,
                              const PadMeasurement& pad) {
  const Eigen::Isometry3d T_cam_pad = toEigen(pad.cMp);
  const Eigen::Matrix3d R = T_level_cam.linear();
  LevelPadPose m;
  m.stamp = stamp;
  m.position = cameraToBody(T_level_cam, T_cam_pad.translation());
  m.covariance = R * pad.covariance_cam * R.transpose();
  const Eigen::Vector3d pad_x = R * T_cam_pad.linear().col(0);
  m.has_yaw = pad_x.head<2>().norm() > 1e-6;
  m.yaw = std::atan2(pad_x.y(), pad_x.x());
  m.yaw_variance = pad.yaw_variance;
  return m;
}

}  // namespace tag_servo
