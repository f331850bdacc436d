#include "ros/uwb_localizer_ros.h"

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <functional>
#include <sstream>

#include "uwb_localizer/anchor_geometry.h"
#include "uwb_localizer/range_check.h"
#include "uwb_localizer/stamp_guard.h"

namespace uwb_localizer {

namespace {

constexpr double kWarnPeriod = 5.0;  // s, throttle of repeated warnings
// A range fix says nothing about orientation: its variance is reported as huge.
constexpr double kUnknownOrientationVariance = 1e6;

std::string join(const std::vector<std::string>& items) {
  std::ostringstream s;
  for (size_t i = 0; i < items.size(); ++i) s << (i ? ", " : "") << items[i];
  return s.str();
}

// Whether a parameter server value has the type of T: roscpp's getParam() would round
// max_outliers: 1.5 to 2 and take any number for a bool-free int.
bool hasTypeOf(const XmlRpc::XmlRpcValue& v, const int*) {
  return v.getType() == XmlRpc::XmlRpcValue::TypeInt;
}
bool hasTypeOf(const XmlRpc::XmlRpcValue& v, const double*) {
  return v.getType() == XmlRpc::XmlRpcValue::TypeInt ||
         v.getType() == XmlRpc::XmlRpcValue::TypeDouble;
}
bool hasTypeOf(const XmlRpc::XmlRpcValue& v, const bool*) {
  return v.getType() == XmlRpc::XmlRpcValue::TypeBoolean;
}
bool hasTypeOf(const XmlRpc::XmlRpcValue& v, const std::string*) {
  return v.getType() == XmlRpc::XmlRpcValue::TypeString;
}

// Reads ~name (keeping the documented default when unset) and checks it; false with
// `error` naming the key when the value is of the wrong type or fails `valid`.
template <typename T>
bool readParam(const ros::NodeHandle& pnh, const std::string& name, T* value,
               const std::function<bool(const T&)>& valid, const char* requirement,
               std::string* error) {
  XmlRpc::XmlRpcValue raw;
  if (pnh.getParam(name, raw) && (!hasTypeOf(raw, value) || !pnh.getParam(name, *value))) {
    *error = "parameter ~" + name + " has the wrong type (" + requirement + ")";
    return false;
  }
  if (!valid(*value)) {
    std::ostringstream s;
    s << "parameter ~" << name << " = " << *value << " is invalid: " << requirement;
    *error = s.str();
    return false;
  }
  return true;
}

const std::function<bool(const double&)> kPositive = [](const double& v) {
  return std::isfinite(v) && v > 0.0;
};
const std::function<bool(const double&)> kNonNegative = [](const double& v) {
  return std::isfinite(v) && v >= 0.0;
};
const std::function<bool(const bool&)> kAnyBool = [](const bool&) { return true; };

}  // namespace

UwbLocalizerRos::UwbLocalizerRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), updater_(nh, pnh) {}

std::string UwbLocalizerRos::configure() {
  std::string error;
  XmlRpc::XmlRpcValue anchors_value;
  if (!pnh_.getParam("anchors", anchors_value)) {
    return "required parameter ~anchors (map {ID: [x, y, z]}) is not set";
  }
  if (!parseAnchors(anchors_value, &anchors_, &error)) return "parameter ~anchors " + error;
  std::string method = toString(options_.method);
  int max_outliers = options_.max_outliers;
  const bool ok =
      readParam<std::string>(
          pnh_, "method", &method,
          [this](const std::string& m) { return parseSolverMethod(m, &options_.method); },
          "'ml' or 'paper_wls'", &error) &&
      readParam(pnh_, "default_range_std", &default_range_std_, kPositive, "> 0 m", &error) &&
      readParam<std::string>(
          pnh_, "frame_id", &frame_id_, [](const std::string& f) { return !f.empty(); },
          "non-empty frame name", &error) &&
      readParam(pnh_, "max_range", &max_range_, kPositive, "> 0 m", &error) &&
      readParam(pnh_, "max_stamp_age", &max_stamp_age_, kNonNegative, ">= 0 s, 0 = off", &error) &&
      readParam(pnh_, "max_future_stamp", &max_future_stamp_, kPositive, "> 0 s", &error) &&
      readParam(pnh_, "reject_outliers", &options_.reject_outliers, kAnyBool, "bool", &error) &&
      readParam(pnh_, "outlier_threshold_sigma", &options_.outlier_threshold_sigma, kPositive,
                "> 0 sigma", &error) &&
      readParam<int>(
          pnh_, "max_outliers", &max_outliers, [](const int& n) { return n >= 0; }, ">= 0",
          &error) &&
      readParam(pnh_, "planarity_tolerance", &options_.planarity_tolerance, kNonNegative, ">= 0 m",
                &error) &&
      readParam(pnh_, "assume_above_plane", &options_.assume_above_plane, kAnyBool, "bool",
                &error) &&
      readParam(pnh_, "mirror_ambiguity_chi2", &options_.mirror_ambiguity_chi2, kNonNegative,
                ">= 0", &error) &&
      readParam(pnh_, "last_fix_timeout", &last_fix_timeout_, kNonNegative, ">= 0 s", &error) &&
      readParam(pnh_, "height_prior_timeout", &height_prior_timeout_, kNonNegative, ">= 0 s",
                &error) &&
      readParam<double>(
          pnh_, "height_prior_offset", &height_prior_offset_,
          [](const double& v) { return std::isfinite(v); }, "finite m", &error) &&
      readParam<double>(
          pnh_, "static_height_prior", &static_height_prior_,
          [](const double& v) { return !std::isinf(v); }, "finite m, or NaN/unset for none",
          &error) &&
      readParam(pnh_, "smoothing", &smoothing_, kAnyBool, "bool", &error) &&
      readParam(pnh_, "smoothing_acceleration_std", &smoother_options_.acceleration_std, kPositive,
                "> 0 m/s^2", &error) &&
      readParam(pnh_, "smoothing_reset_timeout", &smoother_options_.reset_timeout, kPositive,
                "> 0 s", &error);
  if (!ok) return error;
  options_.max_outliers = max_outliers;

  std::vector<Eigen::Vector3d> positions;
  for (size_t i = 0; i < anchors_.size(); ++i) {
    anchor_index_[anchors_[i].id] = i;
    positions.push_back(anchors_[i].position);
  }
  const AnchorGeometry geometry = analyzeAnchorGeometry(positions, options_.planarity_tolerance);
  if (anchors_.size() < 3 || geometry.layout == AnchorLayout::kCollinear ||
      geometry.layout == AnchorLayout::kSinglePoint) {
    return "the " + std::to_string(anchors_.size()) + " anchors in ~anchors are " +
           (anchors_.size() < 3 ? "too few" : toString(geometry.layout)) +
           ": a tag position cannot be determined (need >= 3 anchors not on one line, >= 4 "
           "not in one plane for a full fix)";
  }
  if (geometry.layout == AnchorLayout::kCoplanar) {
    ROS_WARN(
        "uwb_localizer: the anchors are coplanar (out-of-plane spread %.3f m <= "
        "planarity_tolerance): z is known only up to a mirror across their plane; the side "
        "comes from the height prior, the last fix%s",
        geometry.spread(2), options_.assume_above_plane ? " or is assumed above the plane" : "");
  } else if (geometry.spread(2) < options_.mirror_check_flatness * geometry.spread(1)) {
    ROS_INFO(
        "uwb_localizer: the anchors are nearly coplanar (out-of-plane spread %.2f m vs %.2f m "
        "in plane): z is poorly conditioned near their height; a height prior helps",
        geometry.spread(2), geometry.spread(1));
  }
  return "";
}

bool UwbLocalizerRos::start() {
  const std::string problem = configure();
  if (!problem.empty()) {
    ROS_FATAL("uwb_localizer: %s", problem.c_str());
    return false;
  }
  localizer_.emplace(options_);
  smoother_ = ConstantVelocitySmoother(smoother_options_);

  pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("uwb/pose", 10);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("uwb/anchors", 1, true);
  publishAnchorMarkers();
  ranges_sub_ = nh_.subscribe("uwb/ranges", 10, &UwbLocalizerRos::rangesCallback, this);
  height_sub_ = nh_.subscribe("height_prior", 10, &UwbLocalizerRos::heightCallback, this);

  updater_.setHardwareID("uwb_" + frame_id_);
  updater_.add("UWB fix", this, &UwbLocalizerRos::produceDiagnostics);
  diagnostics_timer_ =
      nh_.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { updater_.update(); });
  ROS_INFO("uwb_localizer: %zu anchors, method %s, listening on %s", anchors_.size(),
           toString(options_.method), ranges_sub_.getTopic().c_str());
  return true;
}

void UwbLocalizerRos::publishAnchorMarkers() {
  visualization_msgs::MarkerArray array;
  for (size_t i = 0; i < anchors_.size(); ++i) {
    visualization_msgs::Marker m;
    m.header.frame_id = frame_id_;
    m.ns = "uwb_anchors";
    m.id = static_cast<int>(i);
    m.type = visualization_msgs::Marker::SPHERE;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.position.x = anchors_[i].position.x();
    m.pose.position.y = anchors_[i].position.y();
    m.pose.position.z = anchors_[i].position.z();
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = m.scale.z = 0.3;
    m.color.r = 1.0f;
    m.color.g = 0.5f;
    m.color.a = 1.0f;
    array.markers.push_back(m);
    m.ns = "uwb_anchor_ids";
    m.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    m.text = anchors_[i].id;
    m.pose.position.z += 0.4;
    m.color.r = m.color.g = m.color.b = 1.0f;
    array.markers.push_back(m);
  }
  markers_pub_.publish(array);
}

void UwbLocalizerRos::resetTimeline() {
  last_stamp_ = ros::Time();
  last_fix_position_.reset();
  height_prior_.reset();
  smoother_.reset();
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
    verdict = uwb_localizer::checkStamp(stamp.toSec(), now.toSec(), newest, max_future_stamp_);
    if (verdict == StampVerdict::kClockWentBack) {
      // A simulation or bag restarted: forget the old timeline instead of calling every
      // new message out of order until the clock catches up with it.
      ++clock_resets_;
      ROS_WARN_THROTTLE(kWarnPeriod,
                        "uwb_localizer: the clock went back (last stamp %.3f s is %.3f s ahead "
                        "of now %.3f s, > ~max_future_stamp %.3f s); timeline, last fix, "
                        "height prior and smoother reset",
                        last_stamp_.toSec(), (last_stamp_ - now).toSec(), now.toSec(),
                        max_future_stamp_);
      resetTimeline();
      verdict = uwb_localizer::checkStamp(stamp.toSec(), now.toSec(), kNone, max_future_stamp_);
    }
  }
  switch (verdict) {
    case StampVerdict::kFuture:
      // Accepting it would make every later, correct message look out of order.
      ++future_stamps_;
      s << "stamp " << stamp << " is " << (stamp - now).toSec()
        << " s in the future (> ~max_future_stamp " << max_future_stamp_ << " s)";
      last_problem_ = s.str();
      ROS_WARN_THROTTLE(kWarnPeriod, "uwb_localizer: dropped %s: %s (%lu so far)", topic,
                        last_problem_.c_str(), future_stamps_);
      return false;
    case StampVerdict::kOutOfOrder:
    case StampVerdict::kClockWentBack:  // cannot follow a reset (newest -inf)
      s << "out-of-order stamp " << stamp << " <= last " << last_stamp_;
      last_problem_ = s.str();
      ROS_WARN_THROTTLE(kWarnPeriod, "uwb_localizer: dropped %s: %s", topic, last_problem_.c_str());
      return false;
    case StampVerdict::kAccept:
      break;
  }
  if (max_stamp_age_ > 0.0 && !now.isZero() && (now - stamp).toSec() > max_stamp_age_) {
    s << "stale stamp " << stamp << ", " << (now - stamp).toSec() << " s old > max_stamp_age "
      << max_stamp_age_ << " s";
    last_problem_ = s.str();
    ROS_WARN_THROTTLE(kWarnPeriod, "uwb_localizer: dropped %s: %s", topic, last_problem_.c_str());
    return false;
  }
  return true;
}

SidePrior UwbLocalizerRos::sidePrior(const ros::Time& stamp) const {
  SidePrior prior;
  if (height_prior_ && std::abs((stamp - height_prior_stamp_).toSec()) <= height_prior_timeout_) {
    prior.height = height_prior_;
  } else if (std::isfinite(static_height_prior_)) {
    prior.height = static_height_prior_;
  }
  if (last_fix_position_ && (stamp - last_fix_stamp_).toSec() <= last_fix_timeout_) {
    prior.last_position = last_fix_position_;
  }
  return prior;
}

void UwbLocalizerRos::heightCallback(const sensor_msgs::Range::ConstPtr& msg) {
  if (!std::isfinite(msg->range) || msg->range < msg->min_range || msg->range > msg->max_range) {
    ROS_WARN_THROTTLE(kWarnPeriod,
                      "uwb_localizer: ignored height prior %f m (not finite or outside the "
                      "sensor's [%f, %f] m)",
                      msg->range, msg->min_range, msg->max_range);
    return;
  }
  height_prior_ = msg->range + height_prior_offset_;
  height_prior_stamp_ = msg->header.stamp;
}

void UwbLocalizerRos::rangesCallback(const landing_msgs::UwbRangeArray::ConstPtr& msg) {
  ++messages_;
  last_problem_.clear();
  last_dropped_ranges_.clear();
  if (!checkStamp(msg->header.stamp)) {
    ++dropped_messages_;
    updater_.update();
    return;
  }
  last_stamp_ = msg->header.stamp;

  std::map<std::string, int> occurrences;
  for (const auto& r : msg->ranges) ++occurrences[r.anchor_id];
  std::vector<RangeMeasurement> measurements;
  std::vector<std::string> ids;
  for (const auto& r : msg->ranges) {
    const auto anchor = anchor_index_.find(r.anchor_id);
    const char* reason = nullptr;
    const RangeCheck check = checkRange(r.range, r.range_std, max_range_);
    if (anchor == anchor_index_.end()) {
      reason = "unknown anchor id";
    } else if (occurrences[r.anchor_id] > 1) {
      // Which of the copies is right cannot be told: none is used.
      reason = "duplicate anchor id";
    } else if (check != RangeCheck::kOk) {
      reason = toString(check);
    }
    if (reason) {
      last_dropped_ranges_.add(reason, r.anchor_id, r.range);
      continue;
    }
    RangeMeasurement m;
    m.anchor = anchors_[anchor->second].position;
    m.range = r.range;
    m.sigma = r.range_std > 0.0 ? r.range_std : default_range_std_;
    measurements.push_back(m);
    ids.push_back(r.anchor_id);
  }
  if (!last_dropped_ranges_.empty()) {
    // Bounded: counts and a few example ids, whatever the message holds.
    ROS_WARN_THROTTLE(kWarnPeriod, "uwb_localizer: dropped %zu of %zu ranges on %s: %s",
                      last_dropped_ranges_.count(), msg->ranges.size(),
                      ranges_sub_.getTopic().c_str(), last_dropped_ranges_.summary().c_str());
  }

  last_fix_ = localizer_->solve(measurements, sidePrior(msg->header.stamp));
  last_used_ids_.clear();
  last_rejected_ids_.clear();
  for (int i : last_fix_.used) last_used_ids_.push_back(ids[i]);
  for (int i : last_fix_.rejected) last_rejected_ids_.push_back(ids[i]);
  if (!last_fix_.ok()) {
    ++failed_fixes_;
    std::ostringstream s;
    s << "no fix: " << toString(last_fix_.status) << " (" << measurements.size()
      << " usable ranges)";
    last_problem_ = s.str();
    ROS_WARN_THROTTLE(kWarnPeriod, "uwb_localizer: %s", last_problem_.c_str());
  } else {
    if (!last_rejected_ids_.empty()) {
      ROS_WARN_THROTTLE(kWarnPeriod, "uwb_localizer: rejected ranges of %s as outliers/NLOS",
                        join(last_rejected_ids_).c_str());
    }
    if (last_fix_.side_source == SideSource::kAssumedAbove ||
        last_fix_.side_source == SideSource::kLowerResidual) {
      ROS_WARN_THROTTLE(kWarnPeriod,
                        "uwb_localizer: z ambiguous (mirror across the anchors' plane), side "
                        "taken by %s; provide a height prior",
                        toString(last_fix_.side_source));
    }
    ++fixes_;
    last_fix_position_ = last_fix_.position;
    last_fix_stamp_ = msg->header.stamp;
    publishFix(msg->header.stamp, last_fix_);
  }
  updater_.update();
}

void UwbLocalizerRos::publishFix(const ros::Time& stamp, const Fix& fix) {
  Eigen::Vector3d position = fix.position;
  Eigen::Matrix3d covariance = fix.covariance;
  if (smoothing_ && smoother_.update(stamp.toSec(), position, covariance)) {
    position = smoother_.position();
    covariance = smoother_.positionCovariance();
  }
  geometry_msgs::PoseWithCovarianceStamped out;
  out.header.stamp = stamp;
  out.header.frame_id = frame_id_;
  out.pose.pose.position.x = position.x();
  out.pose.pose.position.y = position.y();
  out.pose.pose.position.z = position.z();
  out.pose.pose.orientation.w = 1.0;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.pose.covariance[6 * r + c] = covariance(r, c);
    out.pose.covariance[6 * (r + 3) + r + 3] = kUnknownOrientationVariance;
  }
  pose_pub_.publish(out);
}

void UwbLocalizerRos::produceDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& status) {
  using diagnostic_msgs::DiagnosticStatus;
  if (messages_ == 0) {
    status.summary(DiagnosticStatus::WARN, "no ranges received");
  } else if (!last_fix_.ok() || !last_problem_.empty()) {
    status.summary(DiagnosticStatus::ERROR, last_problem_);
  } else if (!last_rejected_ids_.empty() || !last_dropped_ranges_.empty()) {
    status.summary(DiagnosticStatus::WARN, "fix with ranges rejected or dropped");
  } else {
    status.summary(DiagnosticStatus::OK, "fix ok");
  }
  status.add("method", toString(options_.method));
  status.add("anchors used", join(last_used_ids_));
  status.add("anchors rejected (outliers)", join(last_rejected_ids_));
  status.add("ranges dropped (bad input)", last_dropped_ranges_.summary());
  status.add("residual RMS (m)", last_fix_.residual_rms);
  status.add("GDOP", last_fix_.dop.pdop);
  status.add("HDOP", last_fix_.dop.hdop);
  status.add("VDOP", last_fix_.dop.vdop);
  status.add("anchor layout", toString(last_fix_.layout));
  status.add("z side chosen by", toString(last_fix_.side_source));
  status.add("messages", messages_);
  status.add("fixes published", fixes_);
  status.add("messages dropped (stamp)", dropped_messages_);
  status.add("messages dropped (stamp in the future)", future_stamps_);
  status.add("clock went back (timeline resets)", clock_resets_);
  status.add("epochs without fix", failed_fixes_);
}

}  // namespace uwb_localizer
