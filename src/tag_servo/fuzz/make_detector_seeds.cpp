// Writes seed inputs for fuzz_detector (format: detector_input.h) into the directory given
// as argv[1]: frames with rendered tag36h11 tags (libapriltag's bitmaps, scaled, sheared
// and moved between frames), so that the fuzzer starts from images with detections and
// mutates the intrinsics, distortion, attitude and pixels from there. Run by scripts/fuzz.
#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "detector_input.h"

namespace {

using tag_servo::fuzz::DetectorInput;

struct Tag {
  int id;
  double u, v;    // centre, px
  double cell;    // px per tag cell (10 cells with the white border)
  double shear;   // x offset per row, as a share of the row
  double du = 0;  // motion per frame, px
};

void render(const std::vector<Tag>& tags, int frame, int w, int h, apriltag_family_t* family,
            std::vector<uint8_t>* out) {
  std::vector<uint8_t> img(static_cast<size_t>(w) * h);
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) img[r * w + c] = static_cast<uint8_t>(100 + (r * 7 + c * 3) % 40);
  }
  for (const Tag& t : tags) {
    image_u8_t* bits = apriltag_to_image(family, t.id);
    const double size = bits->width * t.cell;
    const double u0 = t.u + frame * t.du - size / 2, v0 = t.v - size / 2;
    for (int r = 0; r < h; ++r) {
      for (int c = 0; c < w; ++c) {
        const double y = (r - v0) / t.cell;
        const double x = (c - u0 - t.shear * (r - t.v)) / t.cell;
        if (x < 0 || y < 0 || x >= bits->width || y >= bits->height) continue;
        img[r * w + c] =
            bits->buf[static_cast<int>(y) * bits->stride + static_cast<int>(x)] ? 230 : 20;
      }
    }
    image_u8_destroy(bits);
  }
  out->insert(out->end(), img.begin(), img.end());
}

void write(const std::string& dir, const std::string& name, const DetectorInput& in,
           const std::vector<Tag>& tags, apriltag_family_t* family) {
  std::vector<uint8_t> data = tag_servo::fuzz::encodeHeader(in);
  for (int f = 0; f < in.frames; ++f) render(tags, f, in.width, in.height, family, &data);
  const std::string path = dir + "/" + name;
  FILE* file = std::fopen(path.c_str(), "wb");
  if (!file || std::fwrite(data.data(), 1, data.size(), file) != data.size()) {
    std::perror(path.c_str());
    std::exit(1);
  }
  std::fclose(file);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT_DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  apriltag_family_t* family = tag36h11_create();
  DetectorInput in;
  in.width = 128;
  in.height = 96;
  write(dir, "seed_centre", in, {{0, 64, 48, 5, 0}}, family);

  in.frames = 3;
  in.period = 2;                                 // 0.1 s
  in.flags = 0x08;                               // with an up vector
  in.up[0] = 0, in.up[1] = 0, in.up[2] = -1000;  // camera looking down
  write(dir, "seed_moving_up", in, {{0, 50, 48, 4, 0, 6}}, family);

  in.frames = 1;
  in.flags = 0x01 | (2 << 1) | 0x08 | (1 << 4);  // raw intrinsics, 5 coefficients, decimate 1.5
  in.fx = 140, in.fy = 138, in.cx = 63.2, in.cy = 47.9;
  const int16_t k[8] = {-120, 30, 2, -1, 5, 0, 0, 0};
  for (int i = 0; i < 8; ++i) in.distortion[i] = k[i];
  write(dir, "seed_distorted", in, {{0, 70, 44, 4.5, 0.15}}, family);

  DetectorInput board;
  board.width = 135;
  board.height = 100;
  board.flags = 0x08 | (1 << 1);  // up vector, 4 coefficients (all zero)
  board.up[2] = -1000;
  board.frames = 2;
  board.period = 1;
  write(dir, "seed_board", board, {{0, 50, 55, 4, 0, 3}, {1, 110, 25, 2, 0, 3}}, family);

  DetectorInput oblique = board;
  oblique.flags = 0x08 | 0x80;  // ROI tracking off
  oblique.up[0] = 300;
  write(dir, "seed_oblique", oblique, {{0, 70, 50, 4, 0.35}}, family);
  tag36h11_destroy(family);
  return 0;
}
