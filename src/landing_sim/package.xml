<?xml version="1.0"?>
<package format="2">
  <name>landing_sim</name>
  <version>0.1.0</version>
  <description>
    Software-in-the-loop simulator of the moving-platform landing: multirotor
    dynamics, mavros-compatible autopilot emulation, UWB ranging and a downward
    camera rendering the AprilTag pad (library landing_sim_render, also used by
    tag_servo's tests).
  </description>
  <maintainer email="landing@example.com">Landing stack maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>pkg-config</buildtool_depend>
  <depend>libvisp-dev</depend>
  <build_depend>libapriltag-dev</build_depend>
  <exec_depend>libapriltag3</exec_depend>

  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>roscpp</depend>
  <depend>rosgraph_msgs</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>image_transport</depend>
  <build_depend>tf2_eigen</build_depend>
  <depend>tf2_ros</depend>
  <depend>diagnostic_updater</depend>
  <depend>landing_common</depend>
  <depend>landing_geometry</depend>
  <depend>landing_msgs</depend>
  <depend>mavros_msgs</depend>
  <depend>std_srvs</depend>

  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
</package>
