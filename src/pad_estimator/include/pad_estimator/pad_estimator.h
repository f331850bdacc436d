// The landing pad relative to the vehicle, as one estimate: the filter (target_filter.h)
// and the ordering of its inputs. ROS-free; PadEstimatorNodelet only converts messages.
//
// The tag poses come late (the camera's latency, 0.37 s in the paper) and the filter fuses
// each at its capture stamp, integrating the vehicle's velocity samples up to it (eq. 13).
// A pose that overtook the velocity sample of its capture (they travel on connections of
// their own) is held until that sample arrives, or velocity_wait_s after the pose did, so
// that the filter never integrates a held velocity where a measured one was on its way.
//
// The estimate handed on (PadEstimate) is everything landing_fsm uses about the pad: no
// consumer predicts, fits or rotates it again.
#pragma once

#include <Eigen/Core>
#include <deque>
#include <string>
#include <vector>

#include "pad_estimator/target_filter.h"

namespace pad_estimator {

struct EstimatorConfig {
  FilterConfig filter;
  double visibility_timeout_s = 1.0;  // s, PadEstimate::visible while the last fused tag
                                      // capture is younger than this
  double velocity_wait_s = 0.3;       // s, how long a tag pose is held for the velocity
                                      // sample at or after its capture
  double input_max_gap_s = 0.1;       // s, the longest velocity interval interpolated across
  // s after the last fused tag capture that the estimate is still predicted (on the
  // vehicle's velocity and the pad's modelled motion), then dropped; >= the filter's
  // reset_timeout_s (after which a new pose starts a new estimate instead). A final
  // descent below the height at which the board fits the image is flown on it: up to
  // landing_fsm's touchdown_timeout_s (4 s) plus the blind descent and its pauses.
  double prediction_timeout_s = 10.0;
  std::string invalidReason() const;  // empty when valid
};

// Which source last corrected the estimate (landing_msgs/LandingTarget SOURCE_*).
enum class Source { kNone = 0, kTag = 1 };

// The estimate at one time, in the level frame (the vehicle's origin, ENU axes).
struct PadEstimate {
  double stamp = 0.0;           // s, the time it is valid for
  bool position_valid = false;  // a confirmed estimate exists; nothing below is set otherwise
  bool visible = false;         // a tag pose fused within visibility_timeout_s
  double age = 0.0;             // s from the last fused tag capture to stamp
  Source source = Source::kNone;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      // m, pad minus vehicle
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      // m/s, relative
  Eigen::Vector3d pad_velocity = Eigen::Vector3d::Zero();  // m/s, the pad's own
  bool acceleration_valid = false;
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  // m/s^2, the pad's own
  bool heading_valid = false;
  double pad_yaw = 0.0;       // rad, from the level frame's x (east), counter-clockwise
  double pad_yaw_rate = 0.0;  // rad/s
  bool height_valid = false;
  double height = 0.0;      // m, the vehicle above the pad
  double height_std = 0.0;  // m
  Eigen::Matrix<double, 9, 9> covariance = Eigen::Matrix<double, 9, 9>::Zero();  // pos vel acc
  double maneuver_probability = 1.0;
  double sway_probability = 0.0;
  double sway_period_s = 0.0;
};

// One measurement as the filter met it (pad_estimator/innovations).
struct MeasurementReport {
  Source source = Source::kTag;
  double stamp = 0.0;  // s, capture
  TargetFilter::Result result = TargetFilter::Result::kInvalid;
  Innovation innovation;
  double gate = 0.0;  // the source's gate on innovation.nis
};

class PadEstimator {
 public:
  explicit PadEstimator(const EstimatorConfig& config);

  // The vehicle's velocity (ENU, m/s) at `stamp`; fuses the held tag poses it now covers.
  void addVehicleVelocity(double stamp, const Eigen::Vector3d& v);
  double newestVehicleVelocity() const { return filter_.newestVehicleVelocity(); }
  // Forgets the velocity samples and the held poses (the clock went back).
  void clearVehicleVelocity();

  // A tag pose (level frame) that arrived at `now`: fused at once when the velocity is known
  // at its capture (or no velocity was ever received), else held.
  void addTagPose(const PositionMeasurement& m, double now);

  // Fuses the held poses that waited velocity_wait_s, drops an estimate whose last tag
  // capture is older than prediction_timeout_s, and returns the estimate at now.
  PadEstimate estimate(double now);

  // The measurements met since the last call, in the order they were fused.
  std::vector<MeasurementReport> takeReports();
  // Tag poses held for their velocity sample now.
  std::size_t heldPoses() const { return held_.size(); }
  // True once when estimate() dropped a lost estimate (the ROS layer logs it).
  bool takeExpired() {
    const bool e = expired_;
    expired_ = false;
    return e;
  }
  const TargetFilter& filter() const { return filter_; }
  const EstimatorConfig& config() const { return config_; }

 private:
  struct Held {
    PositionMeasurement m;
    double arrived = 0.0;  // s
  };
  bool velocityKnownAt(double t) const;
  void fuse(const PositionMeasurement& m);
  // Fuses the held poses from the oldest while `release` says so.
  template <typename Release>
  void releaseHeld(Release release);

  EstimatorConfig config_;
  TargetFilter filter_;
  bool velocity_seen_ = false;
  std::deque<Held> held_;  // in capture order
  std::vector<MeasurementReport> reports_;
  Source last_source_ = Source::kNone;
  bool expired_ = false;
};

}  // namespace pad_estimator
