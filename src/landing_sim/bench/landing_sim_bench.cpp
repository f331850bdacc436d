// Simulated seconds per wall second of the paper scenario with rendering, printed
// beside the render cost per frame and the same loop without the camera (baseline,
// same run). The vehicle is flown by a scripted controller on ground truth.
// Usage: landing_sim_bench [scenario.yaml] [sim_seconds]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "landing_sim/camera_sensor.h"
#include "landing_sim/simulation.h"

namespace {

using Clock = std::chrono::steady_clock;
using landing_sim::CameraSensor;
using landing_sim::Scenario;
using landing_sim::Simulation;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

struct Run {
  double sim_s = 0.0, wall_s = 0.0, render_s = 0.0;
  int frames = 0;
};

// Streams 30 Hz setpoints: OFFBOARD after 1.2 s, go over the pad, descend on it.
Run fly(const Scenario& s, double sim_seconds, bool render) {
  Simulation sim(s, 200.0);
  CameraSensor camera(s, sim.faults());
  Run r;
  std::string why;
  const auto start = Clock::now();
  int k = 0;
  while (!sim.finished() && sim.time() < sim_seconds) {
    if (k++ % 7 == 0) {
      const Eigen::Vector3d to_pad = sim.pad().position - sim.vehicle().position;
      Eigen::Vector3d v = 0.8 * to_pad + sim.pad().velocity;
      v.z() = to_pad.head<2>().norm() < 0.3 ? -0.5 : 0.0;
      sim.onSetpoint(v, 0.0);
      if (sim.time() > 1.2 && sim.autopilot().mode() != "OFFBOARD")
        sim.requestMode("OFFBOARD", &why);
    }
    sim.step();
    if (auto c = sim.takeCameraCapture(); c && render) {
      const auto t0 = Clock::now();
      if (camera.capture(*c)) ++r.frames;
      r.render_s += seconds(Clock::now() - t0);
    }
    camera.popDue(sim.time());
    sim.takeUwbEpoch();
    sim.takeRangefinder();
  }
  r.wall_s = seconds(Clock::now() - start);
  r.sim_s = sim.time();
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : LANDING_SIM_PAPER_SCENARIO;
  const double sim_seconds = argc > 2 ? std::atof(argv[2]) : 60.0;
  try {
    const Scenario s = landing_sim::loadScenario(path);
    const Run baseline = fly(s, sim_seconds, false);
    const Run full = fly(s, sim_seconds, true);
    std::printf("scenario: %s\n", path.c_str());
    std::printf("sim_time_simulated: %.1f s\n", full.sim_s);
    std::printf("real_time_factor_with_rendering: %.2f x\n", full.sim_s / full.wall_s);
    std::printf("render_cost_per_frame: %.2f ms\n", 1e3 * full.render_s / std::max(1, full.frames));
    std::printf("frames_rendered: %d\n", full.frames);
    std::printf("baseline_real_time_factor_without_camera: %.1f x\n",
                baseline.sim_s / baseline.wall_s);
    std::printf("target_real_time_factor: 5.00 x\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "landing_sim_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
