<?xml version="1.0"?>
<package format="2">
  <name>uwb_localizer</name>
  <version>0.1.0</version>
  <description>
    UWB multilateration: the paper's linearised weighted least squares (eq. 2-7), a
    maximum-likelihood refinement with Fisher-information covariance, outlier/NLOS rejection,
    degenerate-geometry detection and CRLB/GDOP helpers in a ROS-free library, and a node
    turning uwb/ranges into uwb/pose.
  </description>
  <maintainer email="landing@example.com">Landing stack maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>eigen</build_depend>
  <depend>landing_common</depend>
  <depend>yaml-cpp</depend>
  <build_export_depend>eigen</build_export_depend>
  <!-- The ROS layer is a node, so only the Eigen-based core is exported. -->
  <build_depend>roscpp</build_depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <build_depend>landing_msgs</build_depend>
  <build_depend>geometry_msgs</build_depend>
  <build_depend>sensor_msgs</build_depend>
  <build_depend>visualization_msgs</build_depend>
  <build_depend>diagnostic_updater</build_depend>
  <build_depend>tf2_eigen</build_depend>
  <exec_depend>roscpp</exec_depend>
  <exec_depend>landing_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>diagnostic_updater</exec_depend>

  <test_depend>rostest</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
