// ROS layer of the UWB localizer: checks each `uwb/ranges` message's stamp, hands its ranges
// to uwb_localizer::FixPipeline (the code uwb_localizer_replay runs) and publishes the fix
// on `uwb/pose`. All names are relative,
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

#include "uwb_localizer/fix_pipeline.h"
#include "uwb_localizer/node_parameters.h"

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
  // clock went back (see landing_common/stamp_guard.h).
  bool checkStamp(const ros::Time& stamp);
  // Forgets the last stamp and the pipeline's timeline (the clock went back).
  void resetTimeline();
  void publishFix(const ros::Time& stamp, const EpochResult& result);
  void produceDiagnostics(diagnostic_updater::DiagnosticStatusWrapper& status);

  ros::NodeHandle nh_, pnh_;
  ros::Subscriber ranges_sub_, height_sub_;
  ros::Publisher pose_pub_, markers_pub_;
  ros::Timer diagnostics_timer_;
  diagnostic_updater::Updater updater_;

  NodeParameters params_;  // documented in config/uwb_localizer.yaml
  std::optional<FixPipeline> pipeline_;
  ros::Time last_stamp_;

  // Diagnostics of the latest message and totals since start.
  EpochResult last_;
  std::string last_problem_;
  unsigned long messages_ = 0, fixes_ = 0, dropped_messages_ = 0, failed_fixes_ = 0;
  unsigned long future_stamps_ = 0, clock_resets_ = 0, height_rejections_ = 0;
};

}  // namespace uwb_localizer
