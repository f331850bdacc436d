#include "tag_servo/camera_model.h"

#include <cmath>
#include <opencv2/calib3d.hpp>

namespace tag_servo {

std::string CameraModel::invalidReason() const {
  if (width <= 0 || height <= 0) return "image size is zero";
  for (double v : {fx, fy, cx, cy}) {
    if (!std::isfinite(v)) return "intrinsics are not finite";
  }
  // Below 1 px a pinhole camera would see all but the last fraction of a degree of a
  // hemisphere: no real camera_info, and ViSP's camera model refuses |f| < machine epsilon
  // with an exception (fuzz_detector: fx = 1e-300 passed the former "> 0" check).
  if (!(fx >= kMinFocalPx && fy >= kMinFocalPx)) return "focal length is below 1 px";
  for (double d : distortion) {
    if (!std::isfinite(d)) return "distortion coefficients are not finite";
  }
  const std::size_t n = distortion.size();
  if (n != 0 && n != 4 && n != 5 && n != 8) {
    return "unsupported number of distortion coefficients (" + std::to_string(n) + ")";
  }
  return "";
}

bool CameraModel::hasDistortion() const {
  for (double d : distortion) {
    if (d != 0.0) return true;
  }
  return false;
}

vpCameraParameters CameraModel::visp() const { return vpCameraParameters(fx, fy, cx, cy); }

std::vector<Eigen::Vector2d> CameraModel::undistort(const std::vector<Eigen::Vector2d>& raw) const {
  if (!hasDistortion() || raw.empty()) return raw;
  std::vector<cv::Point2d> in, out;
  in.reserve(raw.size());
  for (const auto& p : raw) in.emplace_back(p.x(), p.y());
  const cv::Matx33d k(fx, 0, cx, 0, fy, cy, 0, 0, 1);
  cv::undistortPoints(in, out, k, distortion, cv::noArray(), k);
  std::vector<Eigen::Vector2d> ideal;
  ideal.reserve(out.size());
  for (const auto& p : out) ideal.emplace_back(p.x, p.y);
  return ideal;
}

Eigen::Vector2d CameraModel::project(const Eigen::Vector3d& p) const {
  return {cx + fx * p.x() / p.z(), cy + fy * p.y() / p.z()};
}

}  // namespace tag_servo
