// The one camera model of the stack: a pinhole with optional plumb-bob / rational
// polynomial distortion, exactly as sensor_msgs/CameraInfo describes it (K, D), or made
// from a field of view as the simulator's scenario gives it. tag_servo undistorts its
// detections with it, the simulator renders with it, board_visibility derives its heights
// from it.
//
// Pixel convention (ViSP's and ROS'): pixel centres have integer coordinates, so an image
// `width` pixels wide spans u in [-0.5, width - 0.5].
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace landing_geometry {

// sensor_msgs/CameraInfo's distortion models (distortion_model and the meaning of D).
enum class DistortionModel {
  kPlumbBob,            // "plumb_bob": k1 k2 p1 p2 [k3] (OpenCV's 4 or 5 coefficients)
  kRationalPolynomial,  // "rational_polynomial": k1 k2 p1 p2 k3 k4 k5 k6
  kEquidistant,         // "equidistant": fisheye k1 k2 k3 k4 (OpenCV's fisheye model)
};

// The CameraInfo name of a model, and the model of a name (false for any other name).
const char* distortionModelName(DistortionModel model);
bool distortionModelOf(const std::string& name, DistortionModel* model);

// The smallest focal length (px) a camera may have: 1 px is a field of view within a
// fraction of a degree of 180 deg for any image size, and ViSP refuses |f| < epsilon.
constexpr double kMinFocalPx = 1.0;

struct PinholeCamera {
  int width = 0;    // px
  int height = 0;   // px
  double fx = 0.0;  // px, focal length along u
  double fy = 0.0;  // px, focal length along v
  double cx = 0.0;  // px, principal point
  double cy = 0.0;
  // D in `model`'s order. Empty (or all zero) = none.
  DistortionModel model = DistortionModel::kPlumbBob;
  std::vector<double> distortion;

  // Square pixels, principal point at the image centre ((width - 1) / 2, (height - 1) / 2),
  // fx = fy = (width / 2) / tan(hfov / 2): the field of view spans exactly the outer edges
  // of the first and last columns. No distortion.
  static PinholeCamera fromFieldOfView(int width, int height, double hfov_deg);

  // Empty when usable, else why not (a focal length below kMinFocalPx, non-finite
  // intrinsics, zero size, a number of distortion coefficients the model does not have:
  // plumb_bob 4, 5 or 8 (an 8-coefficient plumb_bob is read as rational, as OpenCV does),
  // rational_polynomial 8, equidistant 4).
  std::string invalidReason() const;
  bool valid() const { return invalidReason().empty(); }
  bool hasDistortion() const;

  // Ideal pinhole projection of a camera-frame point (optical frame, z > 0 required).
  Eigen::Vector2d project(const Eigen::Vector3d& p_cam) const;
  // Where the point appears in the raw image: distortPoint(project(p_cam)).
  Eigen::Vector2d projectToImage(const Eigen::Vector3d& p_cam) const;

  // Ideal pinhole pixel -> the raw (distorted) pixel the lens puts it on.
  Eigen::Vector2d distortPoint(const Eigen::Vector2d& ideal) const;
  // Raw (distorted) pixel -> ideal pinhole pixel with the same intrinsics: the inverse of
  // distortPoint() by Newton's method, to 1e-12 of the focal length wherever the lens is
  // monotonic (OpenCV's undistortPoints without a criterion stops after 5 fixed-point
  // steps, converged or not). Identity without distortion.
  Eigen::Vector2d undistortPoint(const Eigen::Vector2d& raw) const;
  std::vector<Eigen::Vector2d> undistort(const std::vector<Eigen::Vector2d>& raw) const;
};

}  // namespace landing_geometry
