// Converts a raw image buffer, described like sensor_msgs/Image, to the mono8
// image the detector needs, without depending on ROS.
#pragma once

#include <visp3/core/vpImage.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace tag_servo {

struct RawImage {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;  // bytes available at data
  int width = 0;
  int height = 0;
  std::size_t step = 0;  // bytes per row
  std::string encoding;  // sensor_msgs/image_encodings name
  bool big_endian = false;
};

// Smallest image side the detector is run on: a tag needs at least ~10 px.
constexpr int kMinImageSide = 16;

// Supports mono8, 8UC1, mono16, 16UC1, rgb8, bgr8, rgba8, bgra8 (16-bit images are
// scaled by 1/256). Returns an empty string on success, else why the image is refused.
std::string toMono8(const RawImage& raw, vpImage<unsigned char>& out);

}  // namespace tag_servo
