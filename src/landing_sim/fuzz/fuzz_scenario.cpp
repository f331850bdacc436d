// libFuzzer target (built and run by scripts/fuzz, not by catkin): random text through
// parseScenario. Its contract: a Scenario, or a ScenarioError naming the key; anything else
// (another exception, a crash, a sanitizer report) aborts. A parsed scenario must also be
// usable as the simulator uses it: the camera model accepts its camera block, fault anchor
// indices are in range, durations and rates positive, numbers finite.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>

#include "landing_sim/camera_model.h"
#include "landing_sim/scenario.h"

namespace {

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_scenario: invariant broken on a parsed scenario: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  landing_sim::Scenario s;
  try {
    s = landing_sim::parseScenario(text);
  } catch (const landing_sim::ScenarioError& e) {
    if (std::string(e.what()).rfind("scenario: ", 0) != 0) fail("error message without prefix");
    return 0;
  }
  landing_sim::CameraModel camera(s.camera);  // throws (and aborts here) if invalid
  if (!(s.duration_s > 0.0) || !std::isfinite(s.duration_s)) fail("duration");
  if (s.uwb.anchors.empty()) fail("no anchors");
  for (const auto& a : s.uwb.anchors) {
    if (!a.allFinite()) fail("anchor not finite");
  }
  if (!(s.uwb.rate_hz > 0.0)) fail("uwb rate");
  if (!s.vehicle.start.allFinite() || !(s.vehicle.start.z() > s.vehicle.gear_height)) {
    fail("vehicle start");
  }
  if (!s.board.invalidReason().empty()) fail("board");
  if (!(s.board.pad_size > 0.0)) fail("pad size");
  for (const auto& f : s.faults) {
    if (!(f.at_s >= 0.0) || !(f.duration_s > 0.0)) fail("fault times");
    for (int a : f.anchors) {
      if (a < 0 || a >= static_cast<int>(s.uwb.anchors.size())) fail("fault anchor index");
    }
  }
  if (!(s.autopilot.rangefinder_max > s.autopilot.rangefinder_min)) fail("rangefinder");
  return 0;
}
