// The frame conventions of the stack, once (docs/architecture.md, "Frames"):
// - base_link: FLU body frame; base_stabilized: base_link without roll and pitch.
// - camera_link: the camera's mount frame in base_link (a rotation from roll, pitch, yaw
//   and an offset); camera_optical_frame: z along the optical axis, x image right, y image
//   down (REP 103).
// - pad frame: z up out of the pad, origin at its centre; tag frames: board.h.
#pragma once

#include <Eigen/Geometry>
#include <array>

namespace landing_geometry {

// Paper eq. 10: body <- frame rotation from yaw (phi), pitch (theta), roll (psi), fixed
// axes, R = Rz(yaw) Ry(pitch) Rx(roll) (ROS' RPY).
Eigen::Matrix3d rotationYawPitchRoll(double yaw, double pitch, double roll);

// Yaw (rad, ENU, about z) of an attitude quaternion (world <- body): the heading of the
// body x axis projected on the horizontal plane.
double yawOf(const Eigen::Quaterniond& q_world_body);

// Rotation about z by yaw (level <- base_stabilized).
Eigen::Matrix3d yawRotation(double yaw);

// Orientation of base_stabilized in base_link (the tf base_link -> base_stabilized):
// removes roll and pitch, keeps heading.
Eigen::Quaterniond stabilizedInBody(const Eigen::Quaterniond& q_world_body);

// base_link -> camera_link of a mount given as roll, pitch, yaw (deg, R as above) and the
// camera_link origin in base_link (m). Zero angles: camera_link = base_link.
Eigen::Isometry3d mountInBase(const std::array<double, 3>& rpy_deg,
                              const std::array<double, 3>& xyz_m);

// camera_link -> camera_optical_frame of the downward camera: optical z = -z (down),
// x = -y (image right = vehicle right), y = -x (image down = vehicle back).
Eigen::Isometry3d downwardOpticalInCameraLink();

}  // namespace landing_geometry
