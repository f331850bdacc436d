// Standalone node: loads pad_estimator/PadEstimatorNodelet into this process.
#include <nodelet/loader.h>
#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "pad_estimator");
  nodelet::Loader loader;
  nodelet::M_string remappings(ros::names::getRemappings());
  nodelet::V_string args(argv + 1, argv + argc);
  if (!loader.load(ros::this_node::getName(), "pad_estimator/PadEstimatorNodelet", remappings,
                   args)) {
    ROS_FATAL("pad_estimator: could not load pad_estimator/PadEstimatorNodelet");
    return 1;
  }
  ros::spin();
  return 0;
}
