// What a distorted lens does to the rendered image. The pad is rendered through an ideal
// pinhole with the lens' focal lengths, wide enough to hold every raw pixel's ray; each raw
// pixel then takes the ideal image's value at PinholeCamera::undistortPoint of its centre
// (bilinear), which is exactly what the lens maps there. ROS-free.
#pragma once

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpImage.h>

#include <cstdint>
#include <vector>

#include "landing_geometry/camera.h"

namespace landing_sim {

class LensWarp {
 public:
  // The ideal image is at most kMaxIdealScale times the raw one along each axis; the rays of
  // a lens beyond it (a fisheye towards 180 deg) see the sky grey.
  static constexpr double kMaxIdealScale = 4.0;

  // `lens`: the true camera, with its distortion (valid, as CameraModel checks).
  explicit LensWarp(const landing_geometry::PinholeCamera& lens);

  // The ideal pinhole to render with, and its image size.
  const vpCameraParameters& idealIntrinsics() const { return ideal_; }
  int idealWidth() const { return ideal_width_; }
  int idealHeight() const { return ideal_height_; }

  // `ideal` (idealHeight x idealWidth) seen through the lens, into `raw` (the lens' size).
  void apply(const vpImage<unsigned char>& ideal, vpImage<unsigned char>& raw) const;

 private:
  struct Tap {  // the ideal image's 2 x 2 block at `index` (row-major), bilinear weights
    std::int32_t index = -1;  // -1: outside the ideal image
    float wx = 0.0f, wy = 0.0f;
  };
  int width_ = 0, height_ = 0;
  int ideal_width_ = 0, ideal_height_ = 0;
  vpCameraParameters ideal_;
  std::vector<Tap> taps_;
};

}  // namespace landing_sim
