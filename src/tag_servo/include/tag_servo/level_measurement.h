// The filter's measurement from one pad pose: the pad centre (eq. 9), its covariance and
// the pad's heading, all rotated from the camera into the level frame.
#pragma once

#include <Eigen/Geometry>

#include "tag_servo/pad_pose.h"
#include "tag_servo/target_filter.h"

namespace tag_servo {

// T_level_cam: the camera in the level frame at the capture (IMU attitude times mount).
// The heading is the pad's x axis in the level frame (the pad lies level, so the angle
// about the vertical is its turn about its normal); none when that axis is vertical.
PositionMeasurement levelMeasurement(double stamp, const Eigen::Isometry3d& T_level_cam,
                                     const PadMeasurement& pad);

}  // namespace tag_servo
