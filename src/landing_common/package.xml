<?xml version="1.0"?>
<package format="2">
  <name>landing_common</name>
  <version>0.1.0</version>
  <description>
    The small helpers that more than one package of the landing stack needs, kept once:
    ROS-free, the admission of a message stamp into a node's timeline (future stamps
    refused, a clock that went back detected); for the ROS layers, the strict reading of a
    node's parameters (a wrong type or range refuses the start-up, naming the key) and
    sensor_msgs/CameraInfo to and from the stack's camera model (landing_geometry).
  </description>
  <maintainer email="landing@example.com">Landing stack maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>landing_geometry</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>xmlrpcpp</depend>
  <depend>yaml-cpp</depend>
  <test_depend>rostest</test_depend>
</package>
