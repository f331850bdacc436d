#include "tag_servo/pad_detector.h"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace tag_servo {

std::string PadDetectorConfig::invalidReason() const {
  std::string why = detector.invalidReason();
  if (why.empty()) why = pose.invalidReason();
  if (why.empty()) why = roi.invalidReason();
  if (why.empty()) why = missing_tag.invalidReason();
  return why;
}

namespace {

const PadBoard& checked(const PadBoard& board, const PadDetectorConfig& config) {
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

PadDetector::PadDetector(const PadBoard& board, const PadDetectorConfig& config)
    : board_(checked(board, config)),
      config_(config),
      detector_(config.detector),
      estimator_(board, config.pose),
      roi_(config.roi),
      sizes_(board.sizes()),
      outline_(board.outline()) {
  for (const auto& t : board_.tags) largest_tag_ = std::max(largest_tag_, t.size);
}

PadDetectorResult PadDetector::process(double stamp, const vpImage<unsigned char>& image,
                                       const CameraModel& cam, const Eigen::Vector3d* up_cam) {
  PadDetectorResult r;
  double depth = 0.0, decimate = 0.0;
  if (config_.use_roi) r.roi = roi_.predict(stamp, cam, outline_, &depth);
  if (!r.roi.fullFrame() && largest_tag_ * cam.fx < config_.roi.full_resolution_below_px * depth) {
    decimate = 1.0;
  }
  r.observations = detector_.detect(image, &cam, sizes_, r.roi, decimate);
  r.pad_found = estimate(r.observations, cam, up_cam, r.roi, &r);
  r.roi_hit = r.pad_found && !r.roi.fullFrame();
  if (!r.pad_found && !r.roi.fullFrame()) {
    // The pad left the predicted region (or the prediction was off): search everything.
    r.observations = detector_.detect(image, &cam, sizes_);
    r.pad_found = estimate(r.observations, cam, up_cam, Roi(), &r);
  }
  if (r.pad_found) {
    roi_.update(stamp, r.pad.cMp);
  } else {
    roi_.clear();
  }
  return r;
}

bool PadDetector::estimate(const std::vector<TagObservation>& observations, const CameraModel& cam,
                           const Eigen::Vector3d* up_cam, const Roi& searched,
                           PadDetectorResult* r) const {
  if (!estimator_.estimate(observations, cam, up_cam, &r->pad, &r->why)) return false;
  // Every board tag the detector found counts, fused or not (a tag whose own pose was
  // not level is still there).
  std::set<int> found;
  for (const TagObservation& obs : observations) {
    if (board_.find(obs.id) != nullptr) found.insert(obs.id);
  }
  const std::string contradiction =
      missingTagContradiction(board_, r->pad.cMp, found, cam, searched, config_.missing_tag);
  if (contradiction.empty()) return true;
  r->why = contradiction;
  r->contradicted = true;
  return false;
}

}  // namespace tag_servo
