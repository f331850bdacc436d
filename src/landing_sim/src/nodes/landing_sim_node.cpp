// landing_sim_node: the simulator (landing_sim/ros/sim_node.h).
#include <ros/ros.h>

#include "landing_sim/ros/sim_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "landing_sim");
  return landing_sim::runSimNode(ros::NodeHandle(), ros::NodeHandle("~"));
}
