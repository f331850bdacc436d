// Frame algebra between ViSP poses, the camera, base_link, base_stabilized and the
// level frame (vehicle-centred, ENU axes) the filter runs in. Paper eq. 9-10.
#pragma once

#include <visp3/core/vpHomogeneousMatrix.h>

#include <Eigen/Geometry>

#include "landing_geometry/frames.h"
#include "landing_geometry/visp.h"

namespace tag_servo {

// ViSP <-> Eigen poses, eq. 10's rotation and base_stabilized: the stack's one copy,
// landing_geometry's.
using landing_geometry::rotationYawPitchRoll;
using landing_geometry::stabilizedInBody;
using landing_geometry::toEigen;
using landing_geometry::toVisp;
using landing_geometry::yawOf;
using landing_geometry::yawRotation;

// Rotation angle (rad) between the two poses' orientations and distance (m)
// between their origins.
double rotationDistance(const vpHomogeneousMatrix& a, const vpHomogeneousMatrix& b);
double translationDistance(const vpHomogeneousMatrix& a, const vpHomogeneousMatrix& b);

// Eq. 9: a camera-frame point expressed in the body frame b (here base_stabilized),
// bP = bR cP + bO_c, with T_b_c = (bR, bO_c) from tf.
Eigen::Vector3d cameraToBody(const Eigen::Isometry3d& T_b_c, const Eigen::Vector3d& p_cam);

// The pad normal must point up: 'up' (against gravity) in the camera frame, given
// the camera's pose in a gravity-aligned frame (base_stabilized or the level frame).
Eigen::Vector3d upInCamera(const Eigen::Isometry3d& T_level_cam);

}  // namespace tag_servo
