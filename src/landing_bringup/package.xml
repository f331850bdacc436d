<?xml version="1.0"?>
<package format="2">
  <name>landing_bringup</name>
  <version>0.1.0</version>
  <description>
    Glue of the whole mission: the tools the top-level launch files use
    (tf_relay_filter for bag replays; the world knowledge of a simulator scenario is
    landing_sim's scenario_params) and the closed-loop tests of the full stack in the simulator
    (SITL landings, failsafes, playback, evaluation). Its `launch` is a link to the
    repository's top-level launch/ directory, so that $(find landing_bringup)/launch/...
    reaches the mission launch files from tests and other packages.
  </description>
  <maintainer email="landing@example.com">Landing stack maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>nodelet</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>landing_msgs</exec_depend>
  <exec_depend>landing_sim</exec_depend>
  <exec_depend>uwb_localizer</exec_depend>
  <exec_depend>tag_servo</exec_depend>
  <exec_depend>landing_fsm</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roscpp</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>geometry_msgs</test_depend>
  <test_depend>sensor_msgs</test_depend>
  <test_depend>std_srvs</test_depend>
  <test_depend>mavros_msgs</test_depend>
  <test_depend>nodelet</test_depend>
  <test_depend>tf2_ros</test_depend>
  <test_depend>landing_msgs</test_depend>
  <test_depend>landing_sim</test_depend>
</package>
