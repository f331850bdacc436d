// uwb_localizer_node: UWB multilateration, `uwb/ranges` -> `uwb/pose` (see README.md).
#include <ros/ros.h>

#include "uwb_localizer/ros/uwb_localizer_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "uwb_localizer");
  uwb_localizer::UwbLocalizerRos node{ros::NodeHandle(), ros::NodeHandle("~")};
  if (!node.start()) {
    ROS_FATAL("uwb_localizer: configuration invalid, exiting");
    return 1;
  }
  ros::spin();
  return 0;
}
