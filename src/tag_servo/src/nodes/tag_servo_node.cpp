// Standalone node: loads tag_servo/TagServoNodelet into this process.
#include <nodelet/loader.h>
#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "tag_servo");
  nodelet::Loader loader;
  nodelet::M_string remappings(ros::names::getRemappings());
  nodelet::V_string args(argv + 1, argv + argc);
  if (!loader.load(ros::this_node::getName(), "tag_servo/TagServoNodelet", remappings, args)) {
    ROS_FATAL("tag_servo: could not load tag_servo/TagServoNodelet");
    return 1;
  }
  ros::spin();
  return 0;
}
