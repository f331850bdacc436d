#include "tag_servo/pad_tracker.h"

#include <algorithm>
#include <stdexcept>

namespace tag_servo {

std::string TrackerConfig::invalidReason() const {
  std::string why = detector.invalidReason();
  if (why.empty()) why = pose.invalidReason();
  if (why.empty()) why = roi.invalidReason();
  return why;
}

namespace {

const PadBoard& checked(const PadBoard& board, const TrackerConfig& config) {
  std::string why = board.invalidReason();
  if (why.empty()) why = config.invalidReason();
  if (why.empty() && board.family != config.detector.family) {
    why = "board family '" + board.family + "' differs from the detector's '" +
          config.detector.family + "'";
  }
  if (!why.empty()) throw std::invalid_argument(why);
  return board;
}

}  // namespace

PadTracker::PadTracker(const PadBoard& board, const TrackerConfig& config)
    : board_(checked(board, config)),
      config_(config),
      detector_(config.detector),
      estimator_(board, config.pose),
      roi_(config.roi),
      sizes_(board.sizes()),
      outline_(board.outline()) {
  for (const auto& t : board_.tags) largest_tag_ = std::max(largest_tag_, t.size);
}

TrackResult PadTracker::process(double stamp, const vpImage<unsigned char>& image,
                                const CameraModel& cam, const Eigen::Vector3d* up_cam) {
  TrackResult r;
  double depth = 0.0, decimate = 0.0;
  if (config_.use_roi) r.roi = roi_.predict(stamp, cam, outline_, &depth);
  if (!r.roi.fullFrame() && largest_tag_ * cam.fx < config_.roi.full_resolution_below_px * depth) {
    decimate = 1.0;
  }
  r.observations = detector_.detect(image, &cam, sizes_, r.roi, decimate);
  r.pad_found = estimator_.estimate(r.observations, cam, up_cam, &r.pad, &r.why);
  r.roi_hit = r.pad_found && !r.roi.fullFrame();
  if (!r.pad_found && !r.roi.fullFrame()) {
    // The pad left the predicted region (or the prediction was off): search everything.
    r.observations = detector_.detect(image, &cam, sizes_);
    r.pad_found = estimator_.estimate(r.observations, cam, up_cam, &r.pad, &r.why);
  }
  if (r.pad_found) {
    roi_.update(stamp, r.pad.cMp);
  } else {
    roi_.clear();
  }
  return r;
}

}  // namespace tag_servo
