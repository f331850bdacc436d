#include "landing_sim/camera_sensor.h"

#include <stdexcept>

#include "landing_geometry/visp.h"
#include "landing_sim/random_streams.h"

namespace landing_sim {
using landing_geometry::toVisp;

CameraSensor::CameraSensor(const Scenario& scenario, const FaultSchedule& faults)
    : faults_(faults),
      model_(scenario.camera),
      noise_rng_(makeRng<std::mt19937>(scenario.seed, RngStream::kCameraNoise)) {
  try {
    renderer_ = std::make_unique<PadRenderer>(scenario.board);
    if (model_.pinhole().hasDistortion()) lens_ = std::make_unique<LensWarp>(model_.pinhole());
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(std::string("scenario: tag / board / platform.size: ") + e.what());
  }
}

vpHomogeneousMatrix CameraSensor::cameraFromWorld(const CameraCapture& c) const {
  const vpHomogeneousMatrix wMc = toVisp(c.world_from_base) * model_.baseToOptical();
  return wMc.inverse();
}

vpHomogeneousMatrix CameraSensor::cameraFromPad(const CameraCapture& c) const {
  return cameraFromWorld(c) * toVisp(c.pad.worldFromPad());
}

bool CameraSensor::capture(const CameraCapture& c) {
  if (faults_.cameraBlackout(c.time)) return false;
  CameraFrame frame;
  frame.capture_time = c.time;
  if (faults_.framesFrozen(c.time) && have_last_image_) {
    frame.image = last_image_;
    frame.frozen = true;
  } else {
    if (lens_) {
      ideal_.resize(lens_->idealHeight(), lens_->idealWidth());
      renderer_->render(lens_->idealIntrinsics(), cameraFromPad(c), cameraFromWorld(c), ideal_);
      lens_->apply(ideal_, frame.image);
    } else {
      frame.image.resize(model_.config().height, model_.config().width);
      renderer_->render(model_.intrinsics(), cameraFromPad(c), cameraFromWorld(c), frame.image);
    }
    model_.addNoise(frame.image, noise_rng_);
    last_image_ = frame.image;
    have_last_image_ = true;
  }
  const double latency = model_.config().latency_s + faults_.extraLatency(c.time);
  frame.delivery_time = c.time + latency;
  return delay_.push(c.time, latency, std::move(frame));
}

std::vector<CameraFrame> CameraSensor::popDue(double now) {
  std::vector<CameraFrame> out;
  for (auto& d : delay_.popDue(now)) {
    d.frame.delivery_time = d.due_time;
    out.push_back(std::move(d.frame));
  }
  return out;
}

}  // namespace landing_sim
