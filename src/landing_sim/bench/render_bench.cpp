// Render cost of one 640x480 frame of the paper's camera, per view, beside the
// baseline measured in the same run: ViSP's vpImageSimulator warping the same pad
// texture (bilinear, pad quad only, no ground), which is what the renderer replaces.
// Times are thread CPU time (other processes share the cores), min and mean of N.
#include <visp3/robot/vpImageSimulator.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <functional>
#include <random>

#include "landing_sim/camera_model.h"
#include "landing_sim/pad_renderer.h"

namespace {

double cpuMs() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

struct Timing {
  double min_ms, mean_ms;
};

Timing timeIt(const std::function<void()>& f, int n) {
  f();  // warm up caches
  double best = 1e300, sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double t0 = cpuMs();
    f();
    const double dt = cpuMs() - t0;
    best = std::min(best, dt);
    sum += dt;
  }
  return {best, sum / n};
}

// Camera optical frame in the pad frame: `height` above the pad, tilted `tilt_deg`
// about the camera's x axis from looking straight down.
vpHomogeneousMatrix cameraInPad(double x, double y, double height, double tilt_deg) {
  return vpHomogeneousMatrix(x, y, height, 0, 0, 0) *
         vpHomogeneousMatrix(0, 0, 0, M_PI + tilt_deg * M_PI / 180.0, 0, 0);
}

}  // namespace

int main() {
  using landing_sim::Board;
  using landing_sim::CameraConfig;
  using landing_sim::CameraModel;
  using landing_sim::PadRenderer;
  const int kRuns = 40;
  const CameraModel camera{CameraConfig{}};  // 640x480, 94 deg: the paper's camera
  const vpCameraParameters& cam = camera.intrinsics();
  const Board board = landing_sim::paperBoard();  // tag36h11 id 0, 0.38 m, 0.6 m pad
  const double t0 = cpuMs();
  const PadRenderer renderer(board);
  std::printf("renderer_setup: %.1f ms\n", cpuMs() - t0);
  vpImage<unsigned char> image(480, 640);

  struct View {
    const char* name;
    vpHomogeneousMatrix pMc;
  };
  const View views[] = {
      {"down_2m", cameraInPad(0.1, -0.05, 2.0, 0.0)},
      {"tilted20_5m", cameraInPad(0.0, -5.0 * std::tan(20.0 * M_PI / 180.0), 5.0, 20.0)},
      {"close_0p3m", cameraInPad(0.0, 0.0, 0.3, 0.0)},
      {"grazing80_3m", cameraInPad(0.0, -10.0, 3.0, 80.0)},
      {"pad_out_of_view_10m", cameraInPad(15.0, 10.0, 10.0, 5.0)},
  };
  for (const View& v : views) {
    const vpHomogeneousMatrix cMp = v.pMc.inverse();
    const Timing t = timeIt([&] { renderer.render(cam, cMp, image); }, kRuns);
    std::printf("render_%s: %.2f ms (mean %.2f)\n", v.name, t.min_ms, t.mean_ms);
  }

  std::mt19937 rng(1);
  const Timing noise = timeIt([&] { CameraModel::addGaussianNoise(image, 2.0, rng); }, kRuns);
  std::printf("noise_std2: %.2f ms (mean %.2f)\n", noise.min_ms, noise.mean_ms);

  // Baseline: vpImageSimulator with the same texture on the pad's square.
  const vpImage<unsigned char> texture = renderer.padTexture();
  const double h = board.pad_size / 2.0;
  std::vector<vpPoint> corners = {vpPoint(-h, h, 0), vpPoint(h, h, 0), vpPoint(h, -h, 0),
                                  vpPoint(-h, -h, 0)};
  vpImageSimulator sim;
  sim.setInterpolationType(vpImageSimulator::BILINEAR_INTERPOLATION);
  sim.init(texture, corners);
  for (const View& v : {views[0], views[2]}) {
    sim.setCameraPosition(v.pMc.inverse());
    const Timing t = timeIt([&] { sim.getImage(image, cam); }, kRuns);
    std::printf("baseline_vpImageSimulator_%s: %.2f ms (mean %.2f)\n", v.name, t.min_ms, t.mean_ms);
  }
  return 0;
}
