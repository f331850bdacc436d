// Standalone wrapper: runs landing_fsm/LandingFsmNodelet in its own process with
// the node's name, namespace, remappings and private parameters.
#include <nodelet/loader.h>
#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "landing_fsm");
  nodelet::Loader loader;
  nodelet::M_string remappings(ros::names::getRemappings());
  nodelet::V_string my_argv(argv + 1, argv + argc);
  if (!loader.load(ros::this_node::getName(), "landing_fsm/LandingFsmNodelet", remappings,
                   my_argv)) {
    ROS_FATAL("landing_fsm: could not load landing_fsm/LandingFsmNodelet");
    return 1;
  }
  ros::spin();
  return 0;
}
