// Writes one rendered frame of the paper's pad and camera to an image file, for
// looking at what the simulated camera sees:
//   landing_sim_render_demo OUT.png [height_m=2] [tilt_deg=0] [yaw_deg=0] [noise_std=2]
// The camera is `height_m` above the tag, looking at its centre, its optical axis
// tilted `tilt_deg` from the vertical, image "up" turned `yaw_deg` about the vertical.
#include <visp3/io/vpImageIo.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <random>
#include <string>

#include "landing_sim/camera_model.h"
#include "landing_sim/pad_renderer.h"

namespace {

bool parse(const char* text, double& out) {
  char* end = nullptr;
  out = std::strtod(text, &end);
  return end != text && *end == '\0' && std::isfinite(out);
}

}  // namespace

int main(int argc, char** argv) {
  double values[4] = {2.0, 0.0, 0.0, 2.0};  // height, tilt, yaw, noise
  if (argc < 2 || argc > 6) {
    std::fprintf(stderr, "usage: %s OUT.png [height_m=2] [tilt_deg=0] [yaw_deg=0] [noise_std=2]\n",
                 argv[0]);
    return 2;
  }
  for (int i = 2; i < argc; ++i) {
    if (!parse(argv[i], values[i - 2])) {
      std::fprintf(stderr, "error: argument %d ('%s') is not a number\n", i, argv[i]);
      return 2;
    }
  }
  const double height = values[0], tilt = values[1] * M_PI / 180.0, yaw = values[2] * M_PI / 180.0;
  if (!(height > 0.0) || !(std::abs(tilt) < M_PI / 2)) {
    std::fprintf(stderr, "error: need height_m > 0 and |tilt_deg| < 90\n");
    return 2;
  }
  try {
    const landing_sim::PadRenderer renderer{landing_sim::paperBoard()};
    const landing_sim::CameraModel camera{landing_sim::CameraConfig{}};
    // Looking down (180 deg about x), tilted about the camera's x axis, turned by yaw;
    // then backed off along the optical axis so that it sees the tag centre.
    vpHomogeneousMatrix pMc =
        vpHomogeneousMatrix(0, 0, 0, 0, 0, yaw) * vpHomogeneousMatrix(0, 0, 0, M_PI + tilt, 0, 0);
    const vpColVector z = pMc.getCol(2);
    const double dist = height / std::cos(tilt);
    for (int i = 0; i < 3; ++i) pMc[i][3] = -dist * z[i];
    vpImage<unsigned char> image(camera.config().height, camera.config().width);
    renderer.render(camera.intrinsics(), pMc.inverse(), image);
    std::mt19937 rng(1);
    landing_sim::CameraModel::addGaussianNoise(image, values[3], rng);
    vpImageIo::write(image, argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  std::printf("wrote %s\n", argv[1]);
  return 0;
}
