// Everything uwb_localizer_node does with one epoch of ranges, without ROS, so that the node
// and uwb_localizer_replay run the same code: screening of the raw ranges, the anchors'
// range biases (calibrated, and estimated online), the height measurement, the fix
// (Localizer), a covariance consistent with the residuals, and the optional smoothing.
#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "uwb_localizer/constant_velocity_smoother.h"
#include "uwb_localizer/localizer.h"
#include "uwb_localizer/range_bias_estimator.h"
#include "uwb_localizer/range_check.h"

namespace uwb_localizer {

struct Anchor {
  std::string id;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // antenna, m, frame `uwb`
  double bias = 0.0;  // m, calibrated range bias: the range reads this much too long
};

// One range as a driver reports it.
struct RawRange {
  std::string anchor_id;
  double range = 0.0;      // m
  double range_std = 0.0;  // m, 0 = the default
};

// The node's parameters (config/uwb_localizer.yaml documents each, with its unit and default).
struct PipelineOptions {
  LocalizerOptions localizer;
  double default_range_std = 0.10;  // m
  double max_range = 100.0;         // m
  double last_fix_timeout = 1.0;    // s
  double height_timeout = 0.5;      // s, |height stamp - ranges stamp|
  // A fixed height of the tag (frame uwb) used when no recent measured one exists.
  std::optional<HeightMeasurement> static_height;
  bool estimate_range_bias = false;
  RangeBiasOptions bias;
  // The covariance is inflated by the variance factor the residuals show (chi2 / dof,
  // averaged with this time constant, never below 1), once they hold noise_min_dof degrees
  // of freedom.
  bool adapt_range_noise = true;
  double noise_time_constant = 30.0;  // s
  double noise_min_dof = 20.0;
  bool smoothing = false;
  SmootherOptions smoother;
};

struct EpochResult {
  Fix fix;                 // the solver's, biases removed from the ranges
  bool published = false;  // fix.ok(): a position to publish
  Eigen::Vector3d position = Eigen::Vector3d::Zero();    // published (smoothed if on), m
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // published, m^2
  std::vector<std::string> used_ids, rejected_ids;
  DroppedRanges dropped;  // screened out before the solver
  size_t usable = 0;      // ranges handed to the solver
};

class FixPipeline {
 public:
  // `anchors` must be valid (validateAnchors()).
  FixPipeline(std::vector<Anchor> anchors, const PipelineOptions& options);

  // The latest measured height of the tag, stamped (s).
  void setHeight(double stamp, const HeightMeasurement& height);
  // One epoch of ranges stamped `stamp` (s, increasing).
  EpochResult process(double stamp, const std::vector<RawRange>& ranges);
  // Forgets the timeline: last fix, height, smoother, noise average, online biases.
  void reset();

  // The online estimate (the calibrated biases when estimation is off).
  const RangeBiasEstimator& biases() const { return biases_; }
  // The residuals' variance factor applied to the covariance (>= 1; 1 until enough data).
  double noiseFactor() const;

 private:
  WhitenedEpoch whiten(const std::vector<RangeMeasurement>& measurements,
                       const std::vector<double>& range_sigmas, const std::vector<int>& anchor_of,
                       const FixAiding& aiding, const Fix& fix) const;

  std::vector<Anchor> anchors_;
  std::map<std::string, int> index_;
  PipelineOptions options_;
  Localizer localizer_;
  RangeBiasEstimator biases_;
  ConstantVelocitySmoother smoother_;
  std::optional<Eigen::Vector3d> last_fix_;
  double last_fix_stamp_ = 0.0;
  std::optional<HeightMeasurement> height_;
  double height_stamp_ = 0.0;
  double noise_chi2_ = 0.0, noise_dof_ = 0.0, noise_stamp_ = 0.0;
  bool noise_timed_ = false;
};

// "" or the problem with an anchor list (ids empty or repeated, non-finite values, fewer
// than 3 or collinear anchors), naming the anchor and `source` (e.g. "~anchors").
std::string validateAnchors(const std::vector<Anchor>& anchors, double planarity_tolerance,
                            const std::string& source);

}  // namespace uwb_localizer
