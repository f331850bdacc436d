<?xml version="1.0"?>
<package format="2">
  <name>landing_fsm</name>
  <version>0.1.0</version>
  <description>
    Landing state machine for a multirotor on a moving pad: UWB guidance, visual
    tracking with the paper's position PID (or a ViSP position-based visual servo),
    descent, touchdown and disarm, with the mavros OFFBOARD handshake and failsafes.
  </description>
  <maintainer email="landing@example.com">Landing stack maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>landing_geometry</depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>landing_common</depend>
  <depend>landing_msgs</depend>
  <depend>mavros_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_srvs</depend>
  <depend>diagnostic_updater</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>eigen</depend>
  <depend>visp</depend>

  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
