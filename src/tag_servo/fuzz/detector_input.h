// The input format of fuzz_detector, shared with make_detector_seeds (which writes seed
// inputs with a rendered tag). A fixed header, then the frames' pixels:
//   [0] image width - 8, [1] image height - 8, each mod 128 (8..135 px: random images make
//       the quad search slow, and larger ones find nothing smaller ones do not)
//   [2] flags: bit 0 raw intrinsics (the four doubles as they are: NaN, inf, huge, negative),
//       else fx = fy = width, principal point at the centre; bits 1-2 distortion
//       coefficient count (0, 4, 5, 8); bit 3 an up vector; bits 4-5 decimation
//       (1, 1.5, 2, 3); bit 6 quad_sigma 0.8; bit 7 ROI tracking off
//   [3] frames - 1 (mod 3: 1..3 frames)
//   [4..35] fx, fy, cx, cy (little-endian doubles; used with flag bit 0)
//   [36..51] eight distortion coefficients, int16 / 1000
//   [52..57] up vector, three int16 (normalised; (0, 0, 0) gives a NaN direction)
//   [58..61] camera model width, height (uint16; 0 = the image's)
//   [62] frame period, (b % 16) * 0.05 s (0 = equal stamps); [63] bit 0: stamps decrease
//   [64..] pixels of frame 0, 1, ... row by row; missing bytes repeat the given ones
//   cyclically (mid-grey when there are none).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace tag_servo {
namespace fuzz {

constexpr std::size_t kHeaderSize = 64;

struct DetectorInput {
  int width = 64, height = 64;
  uint8_t flags = 0;
  int frames = 1;
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
  int16_t distortion[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  int16_t up[3] = {0, 0, 0};
  uint16_t camera_width = 0, camera_height = 0;
  uint8_t period = 2, order = 0;
};

inline DetectorInput decodeHeader(const uint8_t* data, std::size_t size) {
  uint8_t h[kHeaderSize] = {};
  std::memcpy(h, data, size < kHeaderSize ? size : kHeaderSize);
  DetectorInput in;
  in.width = 8 + h[0] % 128;
  in.height = 8 + h[1] % 128;
  in.flags = h[2];
  in.frames = 1 + h[3] % 3;
  std::memcpy(&in.fx, h + 4, 8);
  std::memcpy(&in.fy, h + 12, 8);
  std::memcpy(&in.cx, h + 20, 8);
  std::memcpy(&in.cy, h + 28, 8);
  std::memcpy(in.distortion, h + 36, 16);
  std::memcpy(in.up, h + 52, 6);
  std::memcpy(&in.camera_width, h + 58, 2);
  std::memcpy(&in.camera_height, h + 60, 2);
  in.period = h[62];
  in.order = h[63];
  return in;
}

inline std::vector<uint8_t> encodeHeader(const DetectorInput& in) {
  std::vector<uint8_t> h(kHeaderSize, 0);
  h[0] = static_cast<uint8_t>(in.width - 8);
  h[1] = static_cast<uint8_t>(in.height - 8);
  h[2] = in.flags;
  h[3] = static_cast<uint8_t>(in.frames - 1);
  std::memcpy(h.data() + 4, &in.fx, 8);
  std::memcpy(h.data() + 12, &in.fy, 8);
  std::memcpy(h.data() + 20, &in.cx, 8);
  std::memcpy(h.data() + 28, &in.cy, 8);
  std::memcpy(h.data() + 36, in.distortion, 16);
  std::memcpy(h.data() + 52, in.up, 6);
  std::memcpy(h.data() + 58, &in.camera_width, 2);
  std::memcpy(h.data() + 60, &in.camera_height, 2);
  h[62] = in.period;
  h[63] = in.order;
  return h;
}

}  // namespace fuzz
}  // namespace tag_servo
