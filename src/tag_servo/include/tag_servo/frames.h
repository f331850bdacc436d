// Frame algebra between ViSP poses, the camera, base_link, base_stabilized and the
// level frame (vehicle-centred, ENU axes) the filter runs in. Paper eq. 9-10.
#pragma once

#include <visp3/core/vpHomogeneousMatrix.h>

#include <Eigen/Geometry>

namespace tag_servo {

Eigen::Isometry3d toEigen(const vpHomogeneousMatrix& m);
vpHomogeneousMatrix toVisp(const Eigen::Isometry3d& t);

// Rotation angle (rad) between the two poses' orientations and distance (m)
// between their origins.
double rotationDistance(const vpHomogeneousMatrix& a, const vpHomogeneousMatrix& b);
double translationDistance(const vpHomogeneousMatrix& a, const vpHomogeneousMatrix& b);

// Eq. 10: body <- frame rotation from yaw (phi), pitch (theta), roll (psi),
// R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rotationYawPitchRoll(double yaw, double pitch, double roll);

// Yaw (rad, ENU, about z) of an attitude quaternion (world <- body).
double yawOf(const Eigen::Quaterniond& q_world_body);

// Orientation of base_stabilized in base_link (the tf base_link -> base_stabilized):
// removes roll and pitch, keeps heading.
Eigen::Quaterniond stabilizedInBody(const Eigen::Quaterniond& q_world_body);

// Eq. 9: a camera-frame point expressed in the body frame b (here base_stabilized),
// bP = bR cP + bO_c, with T_b_c = (bR, bO_c) from tf.
Eigen::Vector3d cameraToBody(const Eigen::Isometry3d& T_b_c, const Eigen::Vector3d& p_cam);

// The pad normal must point up: 'up' (against gravity) in the camera frame, given
// the camera's pose in a gravity-aligned frame (base_stabilized or the level frame).
Eigen::Vector3d upInCamera(const Eigen::Isometry3d& T_level_cam);

// Rotation about z by yaw (level <- base_stabilized).
Eigen::Matrix3d yawRotation(double yaw);

}  // namespace tag_servo
