#include "tag_servo/image_convert.h"

namespace tag_servo {
namespace {

int bytesPerPixel(const std::string& enc) {
  if (enc == "mono8" || enc == "8UC1") return 1;
  if (enc == "mono16" || enc == "16UC1") return 2;
  if (enc == "rgb8" || enc == "bgr8") return 3;
  if (enc == "rgba8" || enc == "bgra8") return 4;
  return 0;
}

}  // namespace

std::string toMono8(const RawImage& raw, vpImage<unsigned char>& out) {
  const int bpp = bytesPerPixel(raw.encoding);
  if (bpp == 0) {
    return "unsupported image encoding '" + raw.encoding +
           "' (use mono8, mono16, rgb8, bgr8, rgba8 or bgra8)";
  }
  if (raw.width < kMinImageSide || raw.height < kMinImageSide) {
    return "image " + std::to_string(raw.width) + "x" + std::to_string(raw.height) +
           " is too small (minimum " + std::to_string(kMinImageSide) + " px a side)";
  }
  const std::size_t row_bytes = static_cast<std::size_t>(raw.width) * bpp;
  if (raw.data == nullptr || raw.step < row_bytes ||
      raw.size < raw.step * static_cast<std::size_t>(raw.height - 1) + row_bytes) {
    return "image buffer is shorter than width, height and step announce";
  }
  out.resize(raw.height, raw.width);
  const bool rgb_first = raw.encoding[0] == 'r';
  for (int r = 0; r < raw.height; ++r) {
    const std::uint8_t* src = raw.data + raw.step * r;
    unsigned char* dst = out[r];
    for (int c = 0; c < raw.width; ++c, src += bpp) {
      switch (bpp) {
        case 1:
          dst[c] = src[0];
          break;
        case 2:  // keep the most significant byte
          dst[c] = raw.big_endian ? src[0] : src[1];
          break;
        default: {  // ITU-R BT.601 luma, integer weights summing to 256
          const int red = rgb_first ? src[0] : src[2];
          const int blue = rgb_first ? src[2] : src[0];
          dst[c] = static_cast<unsigned char>((77 * red + 150 * src[1] + 29 * blue) >> 8);
        }
      }
    }
  }
  return "";
}

}  // namespace tag_servo
