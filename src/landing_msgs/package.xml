<?xml version="1.0"?>
<package format="2">
  <name>landing_msgs</name>
  <version>0.1.0</version>
  <description>
    Messages of the GPS-free moving-platform landing stack: UWB ranges, AprilTag
    detections, the filtered landing target, the state machine status and the
    simulator's landing result.
  </description>
  <maintainer email="landing@example.com">Landing stack maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>

  <test_depend>roscpp</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>mavros_msgs</test_depend>
</package>
