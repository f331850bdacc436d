<?xml version="1.0"?>
<package format="2">
  <name>mavros_msgs</name>
  <version>1.21.0</version>
  <description>
    Minimal wire-compatible subset of mavros_msgs 1.21.0 (State, ExtendedState,
    PositionTarget, CommandBool, SetMode, CommandTOL): same package name, type
    names, fields and constants, hence the same md5sums. Built only when no
    mavros_msgs is installed on the system (see scripts/build).
  </description>
  <maintainer email="landing@example.com">Landing stack maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
</package>
