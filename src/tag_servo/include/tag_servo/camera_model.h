// Pinhole camera with optional plumb-bob distortion, as sensor_msgs/CameraInfo
// describes it, without depending on ROS.
#pragma once

#include <visp3/core/vpCameraParameters.h>

#include <Eigen/Core>
#include <string>
#include <vector>

namespace tag_servo {

// The smallest focal length (px) a camera_info may give: 1 px is a field of view within a
// fraction of a degree of 180 deg for any image size.
constexpr double kMinFocalPx = 1.0;

struct CameraModel {
  int width = 0;
  int height = 0;
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;
  // OpenCV / plumb_bob order: k1 k2 p1 p2 [k3 [k4 k5 k6]]. Empty = no distortion.
  std::vector<double> distortion;

  // Empty when usable, else why not (a focal length below kMinFocalPx or non-finite
  // intrinsics, bad size, unsupported number of coefficients).
  std::string invalidReason() const;
  bool valid() const { return invalidReason().empty(); }
  bool hasDistortion() const;

  // Distortion-free ViSP model; detections are undistorted before it is used.
  vpCameraParameters visp() const;

  // Raw (distorted) pixels -> ideal pinhole pixels with the same intrinsics.
  std::vector<Eigen::Vector2d> undistort(const std::vector<Eigen::Vector2d>& raw) const;

  // Ideal pinhole projection of a camera-frame point (z > 0 required).
  Eigen::Vector2d project(const Eigen::Vector3d& p_cam) const;
};

}  // namespace tag_servo
