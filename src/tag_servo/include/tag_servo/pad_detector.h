// One image in, the board's tags and the fused pad pose out: detection inside the
// ROI predicted from the last detections, full-frame fallback, pose and flip.
// Shared by the nodelet and the benchmark so both run the same code.
#pragma once

#include <visp3/core/vpImage.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "tag_servo/camera_model.h"
#include "tag_servo/missing_tags.h"
#include "tag_servo/pad_board.h"
#include "tag_servo/pad_pose.h"
#include "tag_servo/roi_predictor.h"
#include "tag_servo/tag_detector.h"

namespace tag_servo {

struct PadDetectorConfig {
  DetectorConfig detector;
  PoseConfig pose;
  RoiConfig roi;
  MissingTagConfig missing_tag;  // the board's cross-check of its own detections
  bool use_roi = true;
  std::string invalidReason() const;
};

struct PadDetectorResult {
  std::vector<TagObservation> observations;  // every tag found, configured or not
  bool pad_found = false;
  PadMeasurement pad;         // valid when pad_found
  std::string why;            // when !pad_found: why there is no pose
  Roi roi;                    // region searched first (full frame if none)
  bool roi_hit = false;       // the pad was found inside the ROI, no full-frame search needed
  bool contradicted = false;  // a pose was refused: a board tag it puts in view is missing
};

class PadDetector {
 public:
  PadDetector(const PadBoard& board,
              const PadDetectorConfig& config);  // throws std::invalid_argument

  // stamp: capture time (s), for the ROI prediction. up_cam: unit 'up' in the camera
  // frame at capture, or null when unknown.
  PadDetectorResult process(double stamp, const vpImage<unsigned char>& image,
                            const CameraModel& cam, const Eigen::Vector3d* up_cam);

  // Forgets the tracking history (the ROI prediction): the next image is searched whole.
  void reset() { roi_.clear(); }

  const PadBoard& board() const { return board_; }
  const PadDetectorConfig& config() const { return config_; }

 private:
  PadBoard board_;
  PadDetectorConfig config_;
  TagDetector detector_;
  PadPoseEstimator estimator_;
  RoiPredictor roi_;
  // estimator_ plus the missing-tag cross-check against the region searched.
  bool estimate(const std::vector<TagObservation>& observations, const CameraModel& cam,
                const Eigen::Vector3d* up_cam, const Roi& searched, PadDetectorResult* r) const;

  std::map<int, double> sizes_;
  std::vector<Eigen::Vector3d> outline_;
  double largest_tag_ = 0.0;
};

}  // namespace tag_servo
