// vpDetectorAprilTag wrapper: finds tags (optionally inside a region of
// interest), undistorts their corners and returns both planar pose solutions.
#pragma once

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>
#include <visp3/detection/vpDetectorAprilTag.h>

#include <Eigen/Core>
#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tag_servo/camera_model.h"

namespace tag_servo {

struct DetectorConfig {
  std::string family = "tag36h11";
  double decimate = 2.0;    // quad decimation (>= 1): faster, but small tags are lost
  double quad_sigma = 0.0;  // Gaussian blur (px) before quad detection; 0 = none
  int threads = 1;
  bool refine_edges = true;
  std::string invalidReason() const;
};

// Pixel rectangle [x, x + width) x [y, y + height); width 0 = the whole image.
struct Roi {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
  bool fullFrame() const { return width <= 0 || height <= 0; }
};

// One solution of the planar pose problem: tag frame in the camera optical frame.
struct PoseCandidate {
  vpHomogeneousMatrix cMt;
  double residual_px = 0.0;  // RMS corner reprojection error against the undistorted corners
};

struct TagObservation {
  int id = -1;
  double size = 0.0;                           // m; 0 = id not configured, no pose
  std::array<Eigen::Vector2d, 4> corners_raw;  // px as detected, library order
  std::array<Eigen::Vector2d, 4> corners;      // px, undistorted
  std::array<Eigen::Vector3d, 4> points_tag;   // corners in the tag frame (m), same order
  std::vector<PoseCandidate> candidates;       // 0..2, lowest residual first
};

// Maps a family name ("tag36h11", "tag25h9", "tag16h5", ...) to ViSP's enum;
// throws std::invalid_argument for an unknown one.
vpDetectorAprilTag::vpAprilTagFamily familyFromName(const std::string& name);

// RMS reprojection error (px) of tag-frame points seen at `pixels` under cMt.
double reprojectionRms(const CameraModel& cam, const vpHomogeneousMatrix& cMt,
                       const std::vector<Eigen::Vector3d>& points,
                       const std::vector<Eigen::Vector2d>& pixels);

// Refines cMo by virtual visual servoing on ideal (undistorted) pixels; the result
// stays in the basin of the initial pose, so each flip solution is refined apart.
vpHomogeneousMatrix refinePose(const CameraModel& cam, const vpHomogeneousMatrix& cMo,
                               const std::vector<Eigen::Vector3d>& points,
                               const std::vector<Eigen::Vector2d>& pixels);

// The tag pose with its normal reflected about the line of sight: the start of the
// other planar pose solution (the two normals make equal angles with the ray).
vpHomogeneousMatrix mirroredAboutLineOfSight(const vpHomogeneousMatrix& cMt);

// Key of `sizes` that applies to every id not listed (as in ViSP).
constexpr int kAnyTagId = -1;

class TagDetector {
 public:
  explicit TagDetector(const DetectorConfig& config);  // throws std::invalid_argument
  const DetectorConfig& config() const { return config_; }

  // sizes: tag id -> black-square edge (m), kAnyTagId for every other id; ids without
  // a size are reported without pose.
  // camera may be null (no pose). The ROI is clipped to the image. decimate > 0
  // overrides the configured decimation for this call.
  std::vector<TagObservation> detect(const vpImage<unsigned char>& image, const CameraModel* camera,
                                     const std::map<int, double>& sizes, const Roi& roi = Roi(),
                                     double decimate = 0.0);

 private:
  DetectorConfig config_;
  std::unique_ptr<vpDetectorAprilTag> detector_;
  vpImage<unsigned char> crop_;
};

}  // namespace tag_servo
