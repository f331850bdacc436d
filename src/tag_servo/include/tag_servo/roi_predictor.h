// Predicts where the board will be in the next image from the last detections, so
// the detector only searches a small region (the tracking speed win).
#pragma once

#include <visp3/core/vpHomogeneousMatrix.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "tag_servo/camera_model.h"
#include "tag_servo/tag_detector.h"

namespace tag_servo {

struct RoiConfig {
  double margin = 0.25;            // fraction of the predicted box size added on each side
  int margin_px = 16;              // plus this many pixels on each side
  double max_age_s = 0.5;          // older detections do not predict: full frame
  double max_area_fraction = 0.6;  // a larger ROI is not worth it: full frame
  // Inside the ROI, detect without decimation when the board's largest tag is
  // predicted smaller than this (px): cheap in a small ROI, and it keeps far tags.
  double full_resolution_below_px = 60.0;
  std::string invalidReason() const;
};

class RoiPredictor {
 public:
  explicit RoiPredictor(const RoiConfig& config) : config_(config) {}

  // Records the pad pose (camera frame) found in the image captured at `stamp` (s).
  void update(double stamp, const vpHomogeneousMatrix& cMp);
  void clear() { count_ = 0; }

  // ROI for the image captured at `stamp`: the board outline (pad-frame points)
  // projected at the pose extrapolated with the camera-frame velocity of the last two
  // detections, plus the margin. Full frame when there is nothing recent to predict from.
  // predicted_depth (optional): depth (m) of the pad centre the ROI was made for.
  Roi predict(double stamp, const CameraModel& cam, const std::vector<Eigen::Vector3d>& outline,
              double* predicted_depth = nullptr) const;

 private:
  RoiConfig config_;
  int count_ = 0;
  double stamp_[2] = {0.0, 0.0};  // [0] = latest
  vpHomogeneousMatrix pose_[2];
};

}  // namespace tag_servo
