// One pad pose as pad_estimator fuses it (landing_msgs/PadMeasurement): the pad centre
// (eq. 9), its covariance and the pad's heading, all rotated from the camera into the level
// frame (the vehicle's origin, the IMU's ENU axes).
#pragma once

#include <Eigen/Geometry>

#include "tag_servo/pad_pose.h"

namespace tag_servo {

struct LevelPadPose {
  double stamp = 0.0;                                    // capture time, s
  Eigen::Vector3d position = Eigen::Vector3d::Zero();    // m, pad minus vehicle, level frame
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // m^2
  bool has_yaw = false;                                  // the pad's x axis is not vertical
  double yaw = 0.0;                                      // rad, the pad's x axis in the level frame
  double yaw_variance = 0.0;                             // rad^2
};

// T_level_cam: the camera in the level frame at the capture (IMU attitude times mount).
// The heading is the pad's x axis in the level frame (the pad lies level, so the angle
// about the vertical is its turn about its normal); none when that axis is vertical.
LevelPadPose levelMeasurement(double stamp, const Eigen::Isometry3d& T_level_cam,
                              const PadMeasurement& pad);

}  // namespace tag_servo
