// The simulated downward camera of a trial: renders each capture with PadRenderer
// from the vehicle's true pose (tilt included) through CameraModel's mount and
// intrinsics, adds sensor noise, and holds the frame for camera.latency_s (plus any
// latency spike) before delivery. Faults: camera_blackout drops captures,
// frozen_frames delivers the last pre-fault pixels again under new stamps.
#pragma once

#include <visp3/core/vpImage.h>

#include <memory>
#include <random>
#include <vector>

#include "landing_sim/camera_model.h"
#include "landing_sim/fault_schedule.h"
#include "landing_sim/frame_delay_line.h"
#include "landing_sim/lens_warp.h"
#include "landing_sim/pad_renderer.h"
#include "landing_sim/scenario.h"
#include "landing_sim/simulation.h"

namespace landing_sim {

struct CameraFrame {
  double capture_time = 0.0;   // s, the image's header.stamp
  double delivery_time = 0.0;  // s
  bool frozen = false;         // pixels repeated by a frozen_frames fault
  vpImage<unsigned char> image;
};

class CameraSensor {
 public:
  // Throws ScenarioError if the tag board does not fit the pad (renderer's message).
  CameraSensor(const Scenario& scenario, const FaultSchedule& faults);

  // Returns false if the capture was dropped (blackout, or out of order).
  bool capture(const CameraCapture& capture);
  std::vector<CameraFrame> popDue(double now);

  const CameraModel& model() const { return model_; }
  const PadRenderer& renderer() const { return *renderer_; }
  // Optical frame in the camera: cMp for a given capture (ViSP convention).
  vpHomogeneousMatrix cameraFromPad(const CameraCapture& capture) const;
  vpHomogeneousMatrix cameraFromWorld(const CameraCapture& capture) const;

 private:
  const FaultSchedule& faults_;
  CameraModel model_;
  std::unique_ptr<PadRenderer> renderer_;
  std::unique_ptr<LensWarp> lens_;  // null for a distortion-free camera
  vpImage<unsigned char> ideal_;    // the lens' ideal image, rendered before the warp
  std::mt19937 noise_rng_;
  FrameDelayLine<CameraFrame> delay_;
  vpImage<unsigned char> last_image_;
  bool have_last_image_ = false;
};

}  // namespace landing_sim
