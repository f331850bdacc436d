<?xml version="1.0"?>
<package format="2">
  <name>landing_common</name>
  <version>0.1.0</version>
  <description>
    The small ROS-free helpers that more than one package of the landing stack needs, kept
    once: the admission of a message stamp into a node's timeline (future stamps refused, a
    clock that went back detected).
  </description>
  <maintainer email="landing@example.com">Landing stack maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
</package>
