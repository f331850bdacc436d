// The simulator's ROS node (src/ros/sim_node.cpp): reads ~scenario and the node's
// parameters from pnh, runs the scenario to its end and returns the process exit code
// (0 after a result, 1 on a bad scenario or parameter, with a ROS_FATAL naming it).
#pragma once

#include <ros/node_handle.h>

namespace landing_sim {

int runSimNode(ros::NodeHandle nh, const ros::NodeHandle& pnh);

}  // namespace landing_sim
