// The geometry's ViSP forms, for the packages that compose poses with ViSP (tag_servo's
// pose estimator, the simulator's renderer). Header-only so that landing_geometry itself
// does not link ViSP: a user of this header brings ViSP's include path and libraries.
#pragma once

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <Eigen/Geometry>

#include "landing_geometry/camera.h"

namespace landing_geometry {

inline vpHomogeneousMatrix toVisp(const Eigen::Isometry3d& t) {
  vpHomogeneousMatrix m;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) m[r][c] = t.matrix()(r, c);
  }
  return m;
}

inline Eigen::Isometry3d toEigen(const vpHomogeneousMatrix& m) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) t.matrix()(r, c) = m[r][c];
  }
  return t;
}

// ViSP's distortion-free model of the camera's pinhole (detections are undistorted with
// PinholeCamera::undistort before ViSP sees them).
inline vpCameraParameters toVisp(const PinholeCamera& camera) {
  return vpCameraParameters(camera.fx, camera.fy, camera.cx, camera.cy);
}

}  // namespace landing_geometry
