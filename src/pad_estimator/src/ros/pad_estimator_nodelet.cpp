// Thin ROS layer over pad_estimator_core: tag poses (tag_servo/pad_measurement), the
// vehicle's and the pad's UWB fixes (uwb/pose, pad/uwb/pose), the rangefinder, the
// vehicle's velocity and attitude in; the one estimate of the pad (pad_estimator/target,
// at a fixed rate, predicted to each tick) and each measurement's innovation
// (pad_estimator/innovations) out. It converts and wires; the estimator decides.
#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <landing_msgs/EstimatorInnovation.h>
#include <landing_msgs/LandingTarget.h>
#include <landing_msgs/PadMeasurement.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/Range.h>
#include <tf2_eigen/tf2_eigen.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>

#include "landing_common/stamp_guard.h"
#include "pad_estimator/pad_estimator.h"
#include "pad_estimator/ros/pad_estimator_params.h"

namespace pad_estimator {
namespace {

using landing_common::StampOrder;
using landing_common::StampVerdict;

constexpr double kThrottle = 2.0;  // s between repeats of one warning
constexpr int kResults = TargetFilter::kResults;

landing_msgs::LandingTarget toMsg(const PadEstimate& e, const std::string& frame) {
  landing_msgs::LandingTarget t;
  t.header.stamp = ros::Time(e.stamp);
  t.header.frame_id = frame;
  t.source = static_cast<uint8_t>(e.source);
  t.position_valid = e.position_valid;
  t.visible = e.visible;
  t.age = e.age;
  t.uwb_age = e.uwb_age;
  t.surface_drop = e.surface_drop;
  t.clearance = e.clearance;
  t.position = tf2::toMsg(e.position);
  tf2::toMsg(e.velocity, t.velocity);
  tf2::toMsg(e.pad_velocity, t.pad_velocity);
  t.acceleration_valid = e.acceleration_valid;
  tf2::toMsg(e.acceleration, t.acceleration);
  t.heading_valid = e.heading_valid;
  t.pad_yaw = e.pad_yaw;
  t.pad_yaw_rate = e.pad_yaw_rate;
  t.height_valid = e.height_valid;
  t.height = e.height;
  t.height_std = e.height_std;
  for (int i = 0; i < 9; ++i) {
    for (int j = 0; j < 9; ++j) t.covariance[9 * i + j] = e.covariance(i, j);
  }
  t.maneuver_probability = e.maneuver_probability;
  t.sway_probability = e.sway_probability;
  t.sway_period = e.sway_period_s;
  return t;
}

landing_msgs::EstimatorInnovation toMsg(const MeasurementReport& r) {
  landing_msgs::EstimatorInnovation m;
  m.header.stamp = ros::Time(r.stamp);
  m.source = static_cast<uint8_t>(r.source);
  m.result = TargetFilter::key(r.result);
  m.dof = static_cast<uint32_t>(r.innovation.dof);
  m.gate = r.innovation.gate;
  m.nis = std::numeric_limits<double>::quiet_NaN();
  if (r.innovation.compared) {
    m.nis = r.innovation.nis;
    for (int i = 0; i < r.innovation.dof; ++i) {
      m.innovation.push_back(r.innovation.innovation(i));
      m.innovation_variance.push_back(r.innovation.covariance(i, i));
    }
  }
  return m;
}

}  // namespace

class PadEstimatorNodelet : public nodelet::Nodelet {
 public:
  ~PadEstimatorNodelet() override { NODELET_INFO("pad_estimator: unloading"); }

 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    EstimatorConfig config;
    try {
      config = loadEstimatorParams(pnh, &node_);  // throws naming the bad key
    } catch (const std::exception& e) {
      NODELET_FATAL("pad_estimator: %s", e.what());
      throw;
    }
    estimator_ = std::make_unique<PadEstimator>(config);
    target_pub_ = nh.advertise<landing_msgs::LandingTarget>("pad_estimator/target", 10);
    innovations_pub_ =
        nh.advertise<landing_msgs::EstimatorInnovation>("pad_estimator/innovations", 50);
    velocity_sub_ = nh.subscribe("mavros/local_position/velocity_local", 50,
                                 &PadEstimatorNodelet::onVelocity, this);
    measurement_sub_ =
        nh.subscribe("tag_servo/pad_measurement", 20, &PadEstimatorNodelet::onMeasurement, this);
    vehicle_fix_sub_ = nh.subscribe("uwb/pose", 20, &PadEstimatorNodelet::onVehicleFix, this);
    if (!config.pad_static) {
      pad_fix_sub_ = nh.subscribe("pad/uwb/pose", 20, &PadEstimatorNodelet::onPadFix, this);
    }
    if (node_.use_rangefinder) {
      range_sub_ = nh.subscribe("mavros/distance_sensor/rangefinder", 20,
                                &PadEstimatorNodelet::onRange, this);
      imu_sub_ = nh.subscribe("mavros/imu/data", 20, &PadEstimatorNodelet::onImu, this);
    }
    diagnostics_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh);
    diagnostics_->setHardwareID("pad_estimator");
    diagnostics_->add("pad estimate", this, &PadEstimatorNodelet::diagnose);
    timer_ = nh.createTimer(ros::Duration(1.0 / node_.target_rate_hz),
                            &PadEstimatorNodelet::onTimer, this);
    NODELET_INFO("pad_estimator: target at %.0f Hz in %s axes", node_.target_rate_hz,
                 node_.level_axes_frame.c_str());
  }

  void onVelocity(const geometry_msgs::TwistStampedConstPtr& msg) {
    Eigen::Vector3d v;
    tf2::fromMsg(msg->twist.linear, v);
    if (!v.allFinite()) return problem("vehicle velocity is not finite; ignored");
    std::unique_lock<std::mutex> lock(mutex_);
    const StampVerdict verdict = admit(msg->header.stamp, estimator_->newestVehicleVelocity());
    if (verdict != StampVerdict::kAccept) {
      ++refused_velocity_;
      lock.unlock();
      return refused("vehicle velocity", msg->header.stamp, verdict);
    }
    // velocity_local is ENU (frame map), the level frame's axes.
    estimator_->addVehicleVelocity(msg->header.stamp.toSec(), v);
    publishReports();
  }

  void onMeasurement(const landing_msgs::PadMeasurementConstPtr& msg) {
    PositionMeasurement m;
    m.stamp = msg->header.stamp.toSec();
    tf2::fromMsg(msg->position, m.position);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) m.covariance(i, j) = msg->covariance[3 * i + j];
    }
    m.has_yaw = msg->has_yaw;
    m.yaw = msg->yaw;
    m.yaw_variance = msg->yaw_variance;
    m.surface_radius = msg->surface_radius;
    if (!msg->header.frame_id.empty() && msg->header.frame_id != node_.level_axes_frame) {
      return problem("pad measurement in " + msg->header.frame_id +
                     " axes, not ~level_axes_frame " + node_.level_axes_frame + "; ignored");
    }
    const ros::Time now = ros::Time::now();
    if (!now.isZero() && (msg->header.stamp - now).toSec() > node_.max_future_stamp_s) {
      return problem("pad measurement stamped in the future; ignored",
                     std::to_string((msg->header.stamp - now).toSec()) + " s ahead");
    }
    std::lock_guard<std::mutex> lock(mutex_);
    estimator_->addTagPose(m, now.toSec());  // invalid values: the filter refuses them
    publishReports();
  }

  // A UWB fix (uwb frame: the level frame's ENU axes), its position covariance.
  bool readFix(const geometry_msgs::PoseWithCovarianceStamped& msg, const char* topic,
               Eigen::Vector3d* p, Eigen::Matrix3d* cov) {
    if (!msg.header.frame_id.empty() && msg.header.frame_id != node_.uwb_frame) {
      problem(std::string(topic) + " in frame " + msg.header.frame_id + ", not ~uwb_frame " +
              node_.uwb_frame + "; ignored");
      return false;
    }
    tf2::fromMsg(msg.pose.pose.position, *p);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) (*cov)(i, j) = msg.pose.covariance[6 * i + j];
    }
    if (!p->allFinite() || !cov->allFinite()) {
      problem(std::string(topic) + " not finite; ignored");
      return false;
    }
    return true;
  }

  void onVehicleFix(const geometry_msgs::PoseWithCovarianceStampedConstPtr& msg) {
    Eigen::Vector3d p;
    Eigen::Matrix3d cov;
    if (!readFix(*msg, "uwb/pose", &p, &cov) || future(msg->header.stamp, "uwb/pose")) return;
    std::lock_guard<std::mutex> lock(mutex_);
    estimator_->addVehicleFix(msg->header.stamp.toSec(), p, cov, ros::Time::now().toSec());
    publishReports();
  }

  void onPadFix(const geometry_msgs::PoseWithCovarianceStampedConstPtr& msg) {
    Eigen::Vector3d p;
    Eigen::Matrix3d cov;
    if (!readFix(*msg, "pad/uwb/pose", &p, &cov) || future(msg->header.stamp, "pad/uwb/pose")) {
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    estimator_->addPadFix(msg->header.stamp.toSec(), p, cov);
  }

  void onImu(const sensor_msgs::ImuConstPtr& msg) {
    Eigen::Quaterniond q;
    tf2::fromMsg(msg->orientation, q);
    if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 0.1) return;
    // The beam along the body's -z, in the level frame (the IMU's orientation has map's
    // ENU axes, as the level frame).
    const Eigen::Vector3d beam = -q.normalized().toRotationMatrix().col(2);
    std::lock_guard<std::mutex> lock(mutex_);
    beam_ = beam;
  }

  void onRange(const sensor_msgs::RangeConstPtr& msg) {
    // Out-of-range readings (incl. +-inf, NaN) are "no height", not an error.
    if (!(std::isfinite(msg->range) && msg->range >= msg->min_range &&
          msg->range <= msg->max_range)) {
      return;
    }
    if (future(msg->header.stamp, "rangefinder")) return;
    std::lock_guard<std::mutex> lock(mutex_);
    estimator_->addRange(msg->header.stamp.toSec(), msg->range, beam_, ros::Time::now().toSec());
    publishReports();
  }

  // A stamp further ahead of now than ~max_future_stamp: refused (a clock jump).
  bool future(const ros::Time& stamp, const char* input) {
    const ros::Time now = ros::Time::now();
    if (now.isZero() || (stamp - now).toSec() <= node_.max_future_stamp_s) return false;
    problem(std::string(input) + " stamped in the future; ignored",
            std::to_string((stamp - now).toSec()) + " s ahead");
    return true;
  }

  // With mutex_ held: every measurement the estimator met, on the innovations topic; the
  // refused ones also in the log.
  void publishReports() {
    for (const MeasurementReport& r : estimator_->takeReports()) {
      const int source = static_cast<int>(r.source);
      ++results_[source][static_cast<int>(r.result)];
      if (r.innovation.compared) {
        nis_sum_[source] += r.innovation.nis;
        ++nis_count_[source];
      }
      innovations_pub_.publish(toMsg(r));
      using R = TargetFilter::Result;
      // A gated range is the pad's edge or the ground before the pad is found: expected.
      if (r.result != R::kFused && r.result != R::kStarted && r.source == Source::kTag) {
        pending_problem_ = std::string("tag pose ") + TargetFilter::name(r.result);
      }
    }
  }

  // Stamp admission of the velocity (mutex_ held): refuses stamps too far in the future and
  // resets the history when the clock went back, so that one bad stamp can neither silence
  // the input nor leave it waiting for real time to catch up.
  StampVerdict admit(const ros::Time& stamp, double newest) {
    const ros::Time now = ros::Time::now();
    if (now.isZero()) return StampVerdict::kAccept;  // simulated clock not started
    return admitStamp(stamp.toSec(), now.toSec(), newest, node_.max_future_stamp_s,
                      StampOrder::kAnyOrder, [this] {
                        estimator_->clearVehicleVelocity();
                        ++clock_resets_;
                      });
  }

  void refused(const char* input, const ros::Time& stamp, StampVerdict v) {
    problem(std::string(input) + " message " + name(v) + " ignored",
            "stamp " + std::to_string(stamp.toSec()) + " is " +
                std::to_string((stamp - ros::Time::now()).toSec()) + " s ahead of now");
  }

  void problem(const std::string& what, const std::string& detail = "") {
    NODELET_WARN_THROTTLE(kThrottle, "pad_estimator: %s%s%s", what.c_str(),
                          detail.empty() ? "" : ": ", detail.c_str());
    std::lock_guard<std::mutex> lock(problem_mutex_);
    last_problem_ = detail.empty() ? what : what + ": " + detail;
    last_problem_wall_ = ros::WallTime::now();
  }

  void onTimer(const ros::TimerEvent&) {
    diagnostics_->update();
    const ros::Time now = ros::Time::now();
    if (now.isZero()) return;  // simulated clock not started
    PadEstimate e;
    std::string pending;
    bool expired = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      e = estimator_->estimate(now.toSec());
      publishReports();
      expired = estimator_->takeExpired();
      pending.swap(pending_problem_);
      last_ = e;
    }
    if (!pending.empty()) problem(pending);
    if (expired)
      NODELET_INFO("pad_estimator: pad lost for longer than ~reset_timeout; estimate dropped");
    // Published while an estimate exists (position_valid); an invalid one is news only once.
    if (e.position_valid || published_valid_) target_pub_.publish(toMsg(e, node_.level_axes_frame));
    published_valid_ = e.position_valid;
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
    std::string problem_text;
    bool recent = false;
    {
      std::lock_guard<std::mutex> lock(problem_mutex_);
      problem_text = last_problem_;
      recent = !last_problem_.empty() &&
               (ros::WallTime::now() - last_problem_wall_).toSec() < 2.0 * kThrottle;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (recent) {
      stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, problem_text);
    } else {
      stat.summary(diagnostic_msgs::DiagnosticStatus::OK,
                   last_.position_valid ? (last_.visible ? "tracking" : "predicting (tag unseen)")
                                        : "no estimate");
    }
    static const char* kSourceNames[kSources] = {"", "tag poses", "UWB fixes", "ranges"};
    static const char* kDof[kSources] = {"", "3", "3", "1"};
    for (int src = 1; src < kSources; ++src) {
      for (int i = 0; i < kResults; ++i) {
        if (results_[src][i] == 0) continue;
        stat.add(std::string(kSourceNames[src]) + " " +
                     TargetFilter::key(static_cast<TargetFilter::Result>(i)),
                 results_[src][i]);
      }
      stat.add(
          std::string("mean NIS of ") + kSourceNames[src] + " (" + kDof[src] + " when consistent)",
          nis_count_[src] > 0 ? nis_sum_[src] / nis_count_[src]
                              : std::numeric_limits<double>::quiet_NaN());
    }
    stat.add("measurements held for their velocity sample", estimator_->heldPoses());
    stat.add("s since the last fused UWB fix", last_.uwb_age);
    if (estimator_->filter().mixesModels()) {
      stat.add("manoeuvring model probability", last_.maneuver_probability);
      stat.add("sway model probability", last_.sway_probability);
      stat.add("sway period (s, the likeliest sway model's)", last_.sway_period_s);
    }
    stat.add("velocity messages refused (stamp)", refused_velocity_);
    stat.add("clock went back (velocity history reset)", clock_resets_);
    stat.add("last problem", problem_text);
  }

  EstimatorNodeParams node_;
  std::mutex mutex_;  // estimator_ and the counters below
  std::unique_ptr<PadEstimator> estimator_;
  PadEstimate last_;
  static constexpr int kSources = 4;  // Source values
  int results_[kSources][kResults] = {};
  double nis_sum_[kSources] = {};
  long nis_count_[kSources] = {};
  Eigen::Vector3d beam_ = -Eigen::Vector3d::UnitZ();  // the newest IMU attitude's (level until one)
  int refused_velocity_ = 0, clock_resets_ = 0;
  std::string pending_problem_;
  bool published_valid_ = false;  // timer only
  std::mutex problem_mutex_;
  std::string last_problem_;
  ros::WallTime last_problem_wall_;

  ros::Publisher target_pub_, innovations_pub_;
  ros::Subscriber velocity_sub_, measurement_sub_, vehicle_fix_sub_, pad_fix_sub_, range_sub_,
      imu_sub_;
  ros::Timer timer_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
};

}  // namespace pad_estimator

PLUGINLIB_EXPORT_CLASS(pad_estimator::PadEstimatorNodelet, nodelet::Nodelet)
