// From tag observations to one pad-centre pose: per-tag flip resolution with the
// gravity direction, fusion of every visible board tag into one pose, and a
// covariance that grows with distance and residual.
#pragma once

#include <visp3/core/vpHomogeneousMatrix.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "tag_servo/camera_model.h"
#include "tag_servo/pad_board.h"
#include "tag_servo/tag_detector.h"

namespace tag_servo {

struct PoseConfig {
  // A solution is plausible when its residual <= flip_residual_ratio * best + flip_residual_px;
  // among plausible ones the most level pad wins. Looking straight down both solutions
  // fit equally well, obliquely the wrong one has a clearly larger residual.
  double flip_residual_ratio = 3.0;
  double flip_residual_px = 0.5;
  double max_tilt_deg = 35.0;    // reject a pose whose pad normal is further from up
  double max_residual_px = 3.0;  // reject a fused pose with a larger RMS residual
  double pixel_noise_px = 0.5;   // corner noise floor of the covariance model
  // Constrain the pad normal to the IMU's up (the pad lies level) when the corners
  // agree (residual within the flip plausibility bound of the free pose).
  bool level_pad = true;
  std::string invalidReason() const;
};

// Index of the chosen candidate, -1 if none is acceptable. up_cam = unit 'up' in
// the camera frame, or null when the attitude is unknown (lowest residual wins).
// tilt_rad (optional): angle between the chosen pad normal and up.
int chooseFlip(const std::vector<PoseCandidate>& candidates, const Eigen::Vector3d* up_cam,
               const PoseConfig& config, double* tilt_rad = nullptr);

// Pose of the level pad: cMp with its z axis turned onto up_cam, then translation and
// heading refined (Gauss-Newton on the pixel residual) with the normal held.
vpHomogeneousMatrix refineLevelPose(const CameraModel& cam, const vpHomogeneousMatrix& cMp,
                                    const Eigen::Vector3d& up_cam,
                                    const std::vector<Eigen::Vector3d>& points,
                                    const std::vector<Eigen::Vector2d>& pixels);

// Angle between the pad normal (-z of the tag frame) under cMt and up_cam.
double padTilt(const vpHomogeneousMatrix& cMt, const Eigen::Vector3d& up_cam);

struct TagPose {
  int id = -1;
  vpHomogeneousMatrix cMt;        // chosen solution
  double residual_px = 0.0;       // of the chosen solution
  double residual_alt_px = -1.0;  // of the other one (-1 = none)
};

struct PadMeasurement {
  vpHomogeneousMatrix cMp;         // pad frame in the camera optical frame
  double residual_px = 0.0;        // RMS over every fused corner
  Eigen::Matrix3d covariance_cam;  // pad-centre position covariance, camera frame, m^2
  double yaw_variance = 0.0;       // rad^2, of the pad's heading about its normal
  std::vector<TagPose> tags;       // every board tag that went into the fusion
};

class PadPoseEstimator {
 public:
  PadPoseEstimator(const PadBoard& board, const PoseConfig& config);

  // Fuses the observations of configured board tags into one pad pose. Returns false
  // (with the reason) when no tag gives an acceptable pose.
  bool estimate(const std::vector<TagObservation>& observations, const CameraModel& cam,
                const Eigen::Vector3d* up_cam, PadMeasurement* out, std::string* why) const;

 private:
  PadBoard board_;
  PoseConfig config_;
};

}  // namespace tag_servo
