// The landing pad relative to the vehicle, as one estimate: the filter (target_filter.h)
// and the ordering of its inputs. ROS-free; PadEstimatorNodelet only converts messages.
//
// Sources: tag poses (tag_servo), the pad's and the vehicle's UWB fixes (uwb_localizer; or
// a pad standing at a known position), the rangefinder's height over the pad, and the
// vehicle's velocity (the prediction's input, eq. 13) and tilt (the rangefinder's beam).
// The tag poses come late (the camera's latency, 0.37 s in the paper) and the filter fuses
// each measurement at its own stamp, integrating the vehicle's velocity samples up to it.
// A measurement that overtook the velocity sample of its stamp (they travel on connections
// of their own) is held until that sample arrives, or velocity_wait_s after it did, so
// that the filter never integrates a held velocity where a measured one was on its way.
//
// The estimate handed on (PadEstimate) is everything landing_fsm uses about the pad: no
// consumer predicts, fits or rotates it again.
#pragma once

#include <Eigen/Core>
#include <deque>
#include <limits>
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
  // UWB: a vehicle fix is paired with the newest pad fix within this (s); the pad fix is
  // carried to the vehicle fix's stamp with the estimate's pad velocity.
  double uwb_pair_max_gap_s = 0.3;
  // A pad that stands at a known position (uwb frame, m) instead of carrying a UWB tag.
  bool pad_static = false;
  Eigen::Vector3d pad_static_position = Eigen::Vector3d::Zero();
  double rangefinder_std = 0.02;      // m, 1-sigma of one range along the beam
  double height_timeout_s = 0.3;      // s, PadEstimate::surface_drop is NaN for older ranges
  std::string invalidReason() const;  // empty when valid
};

// Which source last corrected the estimate (landing_msgs/LandingTarget SOURCE_*).
enum class Source { kNone = 0, kTag = 1, kUwb = 2, kRangefinder = 3 };
Source sourceOf(PositionMeasurement::Kind kind);

// The estimate at one time, in the level frame (the vehicle's origin, ENU axes).
struct PadEstimate {
  double stamp = 0.0;           // s, the time it is valid for
  bool position_valid = false;  // a confirmed estimate exists; nothing below is set otherwise
  bool visible = false;         // a tag pose fused within visibility_timeout_s
  double age = 0.0;             // s from the last fused tag capture to stamp (inf: none)
  double uwb_age = 0.0;  // s from the last UWB fix that agreed (fused or held off) (inf: none)
  // m, how much farther the surface under the rangefinder is than the estimate's pad: the
  // newest range's innovation, fused or gated (the ground beside a raised pad reads the
  // pad's height more). NaN without a range within height_timeout_s.
  double surface_drop = 0.0;
  // m, the vehicle above the surface under the rangefinder (the newest range, tilt-corrected),
  // the pad or not: what guidance keeps clear of before a tag pose has measured the pad's
  // height. NaN without a range within height_timeout_s.
  double clearance = 0.0;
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

// One measurement as the filter met it (pad_estimator/innovations); innovation.gate is
// the source's gate on innovation.nis.
struct MeasurementReport {
  Source source = Source::kTag;
  double stamp = 0.0;  // s, capture
  TargetFilter::Result result = TargetFilter::Result::kInvalid;
  Innovation innovation;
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
  // at its capture (or no velocity was ever received), else held. As are the fixes below.
  void addTagPose(const PositionMeasurement& m, double now);
  // The vehicle's UWB fix (uwb frame: ENU axes, m) and its covariance: paired with the pad's
  // fix (or static position) into the relative fix the filter fuses.
  void addVehicleFix(double stamp, const Eigen::Vector3d& p, const Eigen::Matrix3d& cov,
                     double now);
  // The pad's UWB fix (ignored with pad_static).
  void addPadFix(double stamp, const Eigen::Vector3d& p, const Eigen::Matrix3d& cov);
  // A rangefinder reading (m along the beam) and the beam's direction in the level frame
  // (a unit vector, the body's -z turned by the vehicle's attitude): the point it met, and
  // the height over the surface there. The pad's height where that point is on the pad.
  void addRange(double stamp, double range, const Eigen::Vector3d& beam, double now);

  // Fuses the held poses that waited velocity_wait_s, drops an estimate whose last tag
  // capture is older than prediction_timeout_s, and returns the estimate at now.
  PadEstimate estimate(double now);

  // The measurements met since the last call, in the order they were fused.
  std::vector<MeasurementReport> takeReports();
  // Measurements held for their velocity sample now.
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
  struct Fix {
    bool valid = false;
    double stamp = 0.0;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  };
  bool velocityKnownAt(double t) const;
  void add(const PositionMeasurement& m, double now);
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
  Fix pad_fix_;
  Eigen::Vector3d pad_velocity_ = Eigen::Vector3d::Zero();  // of the last valid estimate
  double surface_drop_ = std::numeric_limits<double>::quiet_NaN();
  double surface_drop_stamp_ = -std::numeric_limits<double>::infinity();
  double clearance_ = std::numeric_limits<double>::quiet_NaN();
  double clearance_stamp_ = -std::numeric_limits<double>::infinity();
};

}  // namespace pad_estimator
