#include "uwb_localizer/ros/uwb_localizer_ros.h"

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <tf2_eigen/tf2_eigen.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <sstream>

#include "landing_common/stamp_guard.h"
#include "uwb_localizer/anchor_geometry.h"
#include "uwb_localizer/ros/xmlrpc_param_value.h"

namespace uwb_localizer {

using landing_common::StampVerdict;

namespace {

constexpr double kWarnPeriod = 5.0;  // s, throttle of repeated warnings
// A range fix says nothing about orientation: its variance is reported as huge.
constexpr double kUnknownOrientationVariance = 1e6;

std::string join(const std::vector<std::string>& items) {
  std::ostringstream s;
  for (size_t i = 0; i < items.size(); ++i) s << (i ? ", " : "") << items[i];
  return s.str();
}

}  // namespace

UwbLocalizerRos::UwbLocalizerRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), updater_(nh, pnh) {}

std::string UwbLocalizerRos::configure() {
  XmlRpc::XmlRpcValue raw;
  ParamValue root;
  root.type = ParamValue::Type::kMap;
  // The whole private namespace (nothing set there: an empty map, anchors missing).
  if (ros::param::get(pnh_.getNamespace(), raw)) root = toParamValue(raw);
  params_ = NodeParameters();
  const std::string problem = readNodeParameters(root, &params_);
  if (!problem.empty()) return problem;

  std::vector<Eigen::Vector3d> positions;
  for (const auto& a : params_.anchors) positions.push_back(a.position);
  const LocalizerOptions& options = params_.pipeline.localizer;
  const AnchorGeometry geometry = analyzeAnchorGeometry(positions, options.planarity_tolerance);
  if (geometry.layout == AnchorLayout::kCoplanar) {
    ROS_WARN(
        "uwb_localizer: the anchors are coplanar (out-of-plane spread %.3f m <= "
        "planarity_tolerance): z is known only up to a mirror across their plane; the side "
        "comes from the height, plane_side (%s), the last fix",
        geometry.spread(2), toString(options.plane_side));
  } else if (geometry.spread(2) < options.mirror_check_flatness * geometry.spread(1)) {
    ROS_INFO(
        "uwb_localizer: the anchors are nearly coplanar (out-of-plane spread %.2f m vs %.2f m "
        "in plane): z is poorly conditioned near their height; a height measurement helps",
        geometry.spread(2), geometry.spread(1));
  }
  const bool flat = geometry.layout == AnchorLayout::kCoplanar ||
                    geometry.spread(2) < options.mirror_check_flatness * geometry.spread(1);
  if (flat && params_.pipeline.estimate_range_bias && !params_.pipeline.static_height) {
    ROS_WARN(
        "uwb_localizer: estimate_range_bias with (nearly) coplanar anchors: near their plane a "
        "common range bias and the height off the plane are one unknown: give a height "
        "measurement (%s or static_height_prior)",
        height_sub_ ? height_sub_.getTopic().c_str() : "height_prior");
  }
  return "";
}

bool UwbLocalizerRos::start() {
  const std::string problem = configure();
  if (!problem.empty()) {
    ROS_FATAL("uwb_localizer: %s", problem.c_str());
    return false;
  }
  pipeline_.emplace(params_.anchors, params_.pipeline);

  pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("uwb/pose", 10);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("uwb/anchors", 1, true);
  publishAnchorMarkers();
  ranges_sub_ = nh_.subscribe("uwb/ranges", 10, &UwbLocalizerRos::rangesCallback, this);
  height_sub_ = nh_.subscribe("height_prior", 10, &UwbLocalizerRos::heightCallback, this);

  updater_.setHardwareID("uwb_" + params_.frame_id);
  updater_.add("UWB fix", this, &UwbLocalizerRos::produceDiagnostics);
  diagnostics_timer_ =
      nh_.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { updater_.update(); });
  ROS_INFO("uwb_localizer: %zu anchors, method %s, range bias %s, listening on %s",
           params_.anchors.size(), toString(params_.pipeline.localizer.method),
           params_.pipeline.estimate_range_bias ? "estimated online" : "as calibrated",
           ranges_sub_.getTopic().c_str());
  return true;
}

void UwbLocalizerRos::publishAnchorMarkers() {
  visualization_msgs::MarkerArray array;
  const auto& anchors = params_.anchors;
  for (size_t i = 0; i < anchors.size(); ++i) {
    visualization_msgs::Marker m;
    m.header.frame_id = params_.frame_id;
    m.ns = "uwb_anchors";
    m.id = static_cast<int>(i);
    m.type = visualization_msgs::Marker::SPHERE;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.position = tf2::toMsg(anchors[i].position);
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = m.scale.z = 0.3;
    m.color.r = 1.0f;
    m.color.g = 0.5f;
    m.color.a = 1.0f;
    array.markers.push_back(m);
    m.ns = "uwb_anchor_ids";
    m.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    m.text = anchors[i].id;
    m.pose.position.z += 0.4;
    m.color.r = m.color.g = m.color.b = 1.0f;
    array.markers.push_back(m);
  }
  markers_pub_.publish(array);
}

void UwbLocalizerRos::resetTimeline() {
  last_stamp_ = ros::Time();
  pipeline_->reset();
}

bool UwbLocalizerRos::checkStamp(const ros::Time& stamp) {
  const ros::Time now = ros::Time::now();  // zero until a simulated clock has started
  const double kNone = -std::numeric_limits<double>::infinity();
  const double newest = last_stamp_.isZero() ? kNone : last_stamp_.toSec();
  const std::string topic_name = ranges_sub_.getTopic();
  const char* topic = topic_name.c_str();
  std::ostringstream s;
  if (stamp.isZero()) {
    s << "message with a zero stamp";
    last_problem_ = s.str();
    ROS_WARN_THROTTLE(kWarnPeriod, "uwb_localizer: dropped %s: %s", topic, last_problem_.c_str());
    return false;
  }
  StampVerdict verdict;
  if (now.isZero()) {
    // No clock yet (simulated time not started): only the order can be checked.
    verdict = stamp.toSec() > newest ? StampVerdict::kAccept : StampVerdict::kOutOfOrder;
  } else {
    verdict = landing_common::admitStamp(
        stamp.toSec(), now.toSec(), newest, params_.max_future_stamp,
        landing_common::StampOrder::kIncreasing, [&] {
          // A simulation or bag restarted: forget the old timeline instead of calling every
          // new message out of order until the clock catches up with it.
          ++clock_resets_;
          ROS_WARN_THROTTLE(kWarnPeriod,
                            "uwb_localizer: the clock went back (last stamp %.3f s is %.3f s "
                            "ahead of now %.3f s, > ~max_future_stamp %.3f s); timeline, last "
                            "fix, height prior and smoother reset",
                            last_stamp_.toSec(), (last_stamp_ - now).toSec(), now.toSec(),
                            params_.max_future_stamp);
          resetTimeline();
        });
  }
  switch (verdict) {
    case StampVerdict::kFuture:
      // Accepting it would make every later, correct message look out of order.
      ++future_stamps_;
      s << "stamp " << stamp << " is " << (stamp - now).toSec()
        << " s in the future (> ~max_future_stamp " << params_.max_future_stamp << " s)";
      last_problem_ = s.str();
      ROS_WARN_THROTTLE(kWarnPeriod, "uwb_localizer: dropped %s: %s (%lu so far)", topic,
                        last_problem_.c_str(), future_stamps_);
      return false;
    case StampVerdict::kInvalid:
    case StampVerdict::kOutOfOrder:
    case StampVerdict::kClockWentBack:  // cannot follow a reset (newest -inf)
      s << "out-of-order stamp " << stamp << " <= last " << last_stamp_;
      last_problem_ = s.str();
      ROS_WARN_THROTTLE(kWarnPeriod, "uwb_localizer: dropped %s: %s", topic, last_problem_.c_str());
      return false;
    case StampVerdict::kAccept:
      break;
  }
  if (params_.max_stamp_age > 0.0 && !now.isZero() &&
      (now - stamp).toSec() > params_.max_stamp_age) {
    s << "stale stamp " << stamp << ", " << (now - stamp).toSec() << " s old > max_stamp_age "
      << params_.max_stamp_age << " s";
    last_problem_ = s.str();
    ROS_WARN_THROTTLE(kWarnPeriod, "uwb_localizer: dropped %s: %s", topic, last_problem_.c_str());
    return false;
  }
  return true;
}

void UwbLocalizerRos::heightCallback(const sensor_msgs::Range::ConstPtr& msg) {
  if (!std::isfinite(msg->range) || msg->range < msg->min_range || msg->range > msg->max_range) {
    ROS_WARN_THROTTLE(kWarnPeriod,
                      "uwb_localizer: ignored height prior %f m (not finite or outside the "
                      "sensor's [%f, %f] m)",
                      msg->range, msg->min_range, msg->max_range);
    return;
  }
  pipeline_->setHeight(
      msg->header.stamp.toSec(),
      HeightMeasurement{msg->range + params_.height_prior_offset, params_.height_prior_std});
}

void UwbLocalizerRos::rangesCallback(const landing_msgs::UwbRangeArray::ConstPtr& msg) {
  ++messages_;
  last_problem_.clear();
  if (!checkStamp(msg->header.stamp)) {
    ++dropped_messages_;
    last_.dropped.clear();
    updater_.update();
    return;
  }
  last_stamp_ = msg->header.stamp;

  std::vector<RawRange> ranges;
  ranges.reserve(msg->ranges.size());
  for (const auto& r : msg->ranges) ranges.push_back(RawRange{r.anchor_id, r.range, r.range_std});
  last_ = pipeline_->process(msg->header.stamp.toSec(), ranges);
  if (!last_.dropped.empty()) {
    // Bounded: counts and a few example ids, whatever the message holds.
    ROS_WARN_THROTTLE(kWarnPeriod, "uwb_localizer: dropped %zu of %zu ranges on %s: %s",
                      last_.dropped.count(), msg->ranges.size(), ranges_sub_.getTopic().c_str(),
                      last_.dropped.summary().c_str());
  }
  const Fix& fix = last_.fix;
  if (!last_.published) {
    ++failed_fixes_;
    std::ostringstream s;
    s << "no fix: " << toString(fix.status) << " (" << last_.usable << " usable ranges)";
    last_problem_ = s.str();
    ROS_WARN_THROTTLE(kWarnPeriod, "uwb_localizer: %s", last_problem_.c_str());
  } else {
    if (!last_.rejected_ids.empty()) {
      ROS_WARN_THROTTLE(kWarnPeriod, "uwb_localizer: rejected ranges of %s as outliers/NLOS",
                        join(last_.rejected_ids).c_str());
    }
    if (fix.height_rejected) {
      ++height_rejections_;
      ROS_WARN_THROTTLE(kWarnPeriod,
                        "uwb_localizer: the height measurement disagrees with the ranges and "
                        "was left out (a rangefinder over something other than the ground?)");
    }
    if (fix.side_source == SideSource::kLastFix || fix.side_source == SideSource::kLowerResidual) {
      ROS_WARN_THROTTLE(kWarnPeriod,
                        "uwb_localizer: z ambiguous (mirror across the anchors' plane), side "
                        "taken by %s; give a height measurement or plane_side",
                        toString(fix.side_source));
    }
    ++fixes_;
    publishFix(msg->header.stamp, last_);
  }
  updater_.update();
}

void UwbLocalizerRos::publishFix(const ros::Time& stamp, const EpochResult& result) {
  const Eigen::Vector3d& position = result.position;
  const Eigen::Matrix3d& covariance = result.covariance;
  geometry_msgs::PoseWithCovarianceStamped out;
  out.header.stamp = stamp;
  out.header.frame_id = params_.frame_id;
  out.pose.pose.position = tf2::toMsg(position);
  out.pose.pose.orientation.w = 1.0;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.pose.covariance[6 * r + c] = covariance(r, c);
    out.pose.covariance[6 * (r + 3) + r + 3] = kUnknownOrientationVariance;
  }
  pose_pub_.publish(out);
}

void UwbLocalizerRos::produceDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& status) {
  using diagnostic_msgs::DiagnosticStatus;
  const Fix& fix = last_.fix;
  if (messages_ == 0) {
    status.summary(DiagnosticStatus::WARN, "no ranges received");
  } else if (!last_.published || !last_problem_.empty()) {
    status.summary(DiagnosticStatus::ERROR, last_problem_);
  } else if (!last_.rejected_ids.empty() || !last_.dropped.empty() || fix.height_rejected) {
    status.summary(DiagnosticStatus::WARN, "fix with ranges rejected or dropped");
  } else {
    status.summary(DiagnosticStatus::OK, "fix ok");
  }
  status.add("method", toString(params_.pipeline.localizer.method));
  status.add("anchors used", join(last_.used_ids));
  status.add("anchors rejected (outliers)", join(last_.rejected_ids));
  status.add("ranges dropped (bad input)", last_.dropped.summary());
  status.add("height used", fix.height_used ? "yes" : (fix.height_rejected ? "rejected" : "no"));
  status.add("residual RMS (m)", fix.residual_rms);
  status.add("GDOP", fix.dop.pdop);
  status.add("HDOP", fix.dop.hdop);
  status.add("VDOP", fix.dop.vdop);
  status.add("anchor layout", toString(fix.layout));
  status.add("z side chosen by", toString(fix.side_source));
  status.add("range noise variance factor", pipeline_ ? pipeline_->noiseFactor() : 1.0);
  if (pipeline_) {
    // One line per anchor: the bias removed from its ranges, and what is known of it.
    const RangeBiasEstimator& biases = pipeline_->biases();
    const bool online = params_.pipeline.estimate_range_bias;
    for (int i = 0; i < biases.size(); ++i) {
      std::ostringstream s;
      s.precision(3);
      s << std::fixed << biases.bias(i) << " m";
      if (online) {
        s << " +- " << biases.stddev(i) << " m"
          << (biases.observed(i) ? "" : " (not observed yet: move through the anchors' field)");
      } else {
        s << " (calibrated)";
      }
      status.add("range bias " + params_.anchors[i].id, s.str());
    }
  }
  status.add("messages", messages_);
  status.add("fixes published", fixes_);
  status.add("messages dropped (stamp)", dropped_messages_);
  status.add("messages dropped (stamp in the future)", future_stamps_);
  status.add("clock went back (timeline resets)", clock_resets_);
  status.add("epochs without fix", failed_fixes_);
  status.add("height measurements rejected", height_rejections_);
}

}  // namespace uwb_localizer
