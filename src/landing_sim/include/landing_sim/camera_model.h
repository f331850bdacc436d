// The simulated downward camera apart from rendering: pinhole intrinsics from the
// scenario's `camera:` block, sensor noise, and the static mount transforms
// base_link -> camera_link -> camera_optical_frame (docs/integration.md). ROS-free.
#pragma once

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>

#include <array>
#include <random>
#include <string>
#include <vector>

#include "landing_geometry/camera.h"

namespace landing_sim {

// What camera_info says minus what the lens is: the calibration's error. All zero = a
// perfect calibration (the default).
struct CalibrationError {
  double fx_rel = 0.0;             // published fx = true fx (1 + fx_rel)
  double fy_rel = 0.0;             // published fy = true fy (1 + fy_rel)
  double cx_px = 0.0;              // px, published cx = true cx + cx_px
  double cy_px = 0.0;              // px
  std::vector<double> distortion;  // added to the true coefficients (empty = none)
};

// The scenario's camera block (ARCHITECTURE.md), plus the mount offset.
struct CameraConfig {
  int width = 640;         // px
  int height = 480;        // px
  double hfov_deg = 94.0;  // horizontal field of view of the pinhole focal length, deg
  // The lens (sensor_msgs/CameraInfo's distortion_model and D; camera_info publishes it):
  // plumb_bob (k1 k2 p1 p2 k3), rational_polynomial (8) or equidistant (fisheye k1..k4).
  // Empty = a distortion-free pinhole. fx = fy = (width / 2) / tan(hfov_deg / 2) whatever
  // the model: an equidistant lens of hfov_deg 78.7 spans 94 deg on a 640 px image.
  std::string distortion_model = "plumb_bob";
  std::vector<double> distortion;
  CalibrationError calibration_error;              // camera_info's error against the lens above
  double rate_hz = 8.0;                            // capture rate, Hz
  double latency_s = 0.37;                         // capture -> delivery, s
  double noise_std = 2.0;                          // Gaussian sensor noise, grey levels
  std::array<double, 3> mount_rpy_deg{{0, 0, 0}};  // base_link -> camera_link rotation, deg
  std::array<double, 3> mount_xyz_m{{0, 0, 0}};    // camera_link origin in base_link, m
};

// `lens` as a calibration with error `e` describes it.
landing_geometry::PinholeCamera calibrate(const landing_geometry::PinholeCamera& lens,
                                          const CalibrationError& e);

// Empty when `config` is valid, else a message naming the offending key, e.g.
// "camera.hfov_deg must be in (0, 180), got 200".
std::string validateCameraConfig(const CameraConfig& config);

class CameraModel {
 public:
  // Throws std::invalid_argument with validateCameraConfig()'s message.
  explicit CameraModel(const CameraConfig& config);

  const CameraConfig& config() const { return config_; }

  // The camera: the pinhole of the field of view
  // (landing_geometry::PinholeCamera::fromFieldOfView) with the configured lens; what
  // camera_info publishes.
  const landing_geometry::PinholeCamera& pinhole() const { return pinhole_; }
  // The camera camera_info publishes: pinhole() with the calibration error.
  const landing_geometry::PinholeCamera& calibrated() const { return calibrated_; }
  // Its distortion-free ViSP form (the renderer's, through LensWarp when there is a lens).
  const vpCameraParameters& intrinsics() const { return intrinsics_; }

  // base_link -> camera_link: landing_geometry::mountInBase of mount_rpy_deg (ROS' RPY)
  // and mount_xyz_m. Zero angles: camera_link = base_link (FLU).
  vpHomogeneousMatrix baseToCameraLink() const;

  // camera_link -> camera_optical_frame for the downward camera
  // (landing_geometry::downwardOpticalInCameraLink).
  static vpHomogeneousMatrix cameraLinkToOptical();

  // base_link -> camera_optical_frame (the product of the two above): bMc, the
  // optical frame expressed in base_link.
  vpHomogeneousMatrix baseToOptical() const;

  // Adds this camera's noise (config().noise_std) to `image`.
  void addNoise(vpImage<unsigned char>& image, std::mt19937& rng) const {
    addGaussianNoise(image, config_.noise_std, rng);
  }

  // Adds zero-mean Gaussian noise of `std_grey` grey levels to every pixel, rounds to
  // the nearest level and clamps to 0..255. The Gaussian is drawn by inverse CDF to
  // 2^-16 probability resolution (16 random bits per pixel, tails end at 4.3 std):
  // ~1 ms per 640x480 frame. Deterministic for a given rng state. std_grey <= 0
  // leaves the image as is; a non-finite std_grey throws std::invalid_argument.
  static void addGaussianNoise(vpImage<unsigned char>& image, double std_grey, std::mt19937& rng);

 private:
  CameraConfig config_;
  landing_geometry::PinholeCamera pinhole_;
  landing_geometry::PinholeCamera calibrated_;
  vpCameraParameters intrinsics_;
};

}  // namespace landing_sim
