// ROS layer of the UWB localizer: validates each `uwb/ranges` message, hands the good ranges
// to uwb_localizer::Localizer and publishes the fix on `uwb/pose`. All names are relative,
// so an instance in namespace `pad` serves `pad/uwb/ranges` -> `pad/uwb/pose`.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <landing_msgs/UwbRangeArray.h>
#include <ros/ros.h>
#include <sensor_msgs/Range.h>

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ros/anchor_parameter.h"
#include "uwb_localizer/constant_velocity_smoother.h"
#include "uwb_localizer/localizer.h"
#include "uwb_localizer/range_check.h"

namespace uwb_localizer {

class UwbLocalizerRos {
 public:
  UwbLocalizerRos(ros::NodeHandle nh, ros::NodeHandle pnh);

  // Reads and validates the parameters, then starts the subscriptions. False (after a
  // ROS_FATAL naming the problem) on a configuration the node cannot run with.
  bool start();

  // Reads and validates the parameters (called by start()): "" or the problem, naming the
  // parameter. Warns about a coplanar anchor layout, which can run.
  std::string configure();

 private:
  void publishAnchorMarkers();
  void rangesCallback(const landing_msgs::UwbRangeArray::ConstPtr& msg);
  void heightCallback(const sensor_msgs::Range::ConstPtr& msg);
  // Drops the message (returns false) for a stamp that is zero, stale, more than
  // max_future_stamp ahead of now or not after the last; resets the timeline first when the
  // clock went back (see uwb_localizer/stamp_guard.h).
  bool checkStamp(const ros::Time& stamp);
  // Forgets the last stamp, fix, height prior and smoother state (the clock went back).
  void resetTimeline();
  SidePrior sidePrior(const ros::Time& stamp) const;
  void publishFix(const ros::Time& stamp, const Fix& fix);
  void produceDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& status);

  ros::NodeHandle nh_, pnh_;
  ros::Subscriber ranges_sub_, height_sub_;
  ros::Publisher pose_pub_, markers_pub_;
  ros::Timer diagnostics_timer_;
  diagnostic_updater::Updater updater_;

  // Parameters (documented in config/uwb_localizer.yaml).
  std::vector<NamedAnchor> anchors_;
  std::map<std::string, size_t> anchor_index_;
  LocalizerOptions options_;
  double default_range_std_ = 0.10;
  std::string frame_id_ = "uwb";
  double max_range_ = 100.0;
  double max_stamp_age_ = 1.0;
  double max_future_stamp_ = 0.5;
  double last_fix_timeout_ = 1.0;
  double height_prior_timeout_ = 0.5;
  double height_prior_offset_ = 0.0;
  double static_height_prior_ = std::numeric_limits<double>::quiet_NaN();
  bool smoothing_ = false;
  SmootherOptions smoother_options_;

  std::optional<Localizer> localizer_;
  ConstantVelocitySmoother smoother_;
  ros::Time last_stamp_;
  std::optional<Eigen::Vector3d> last_fix_position_;
  ros::Time last_fix_stamp_;
  std::optional<double> height_prior_;
  ros::Time height_prior_stamp_;

  // Diagnostics of the latest message and totals since start.
  Fix last_fix_;
  std::vector<std::string> last_used_ids_, last_rejected_ids_;
  DroppedRanges last_dropped_ranges_;
  std::string last_problem_;
  unsigned long messages_ = 0, fixes_ = 0, dropped_messages_ = 0, failed_fixes_ = 0;
  unsigned long future_stamps_ = 0, clock_resets_ = 0;
};

}  // namespace uwb_localizer
