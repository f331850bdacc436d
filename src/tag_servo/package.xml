<?xml version="1.0"?>
<package format="2">
  <name>tag_servo</name>
  <version>0.1.0</version>
  <description>
    ViSP AprilTag detector for the landing pad: ROI prediction, a multi-tag landing board,
    flip-free planar pose with the IMU's gravity direction, tf2 camera-to-body
    transform, and the pad's pose in the level frame for pad_estimator. ROS-free core
    library plus a nodelet.
  </description>
  <maintainer email="landing@example.com">Landing stack maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>landing_common</depend>
  <depend>landing_geometry</depend>
  <depend>cv_bridge</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>geometry_msgs</depend>
  <depend>image_transport</depend>
  <depend>landing_msgs</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>tf2</depend>
  <build_depend>tf2_eigen</build_depend>
  <depend>tf2_ros</depend>
  <depend>eigen</depend>
  <depend>libopencv-dev</depend>
  <depend>visp</depend>
  <depend>yaml-cpp</depend>
  <build_depend>libapriltag-dev</build_depend>

  <test_depend>landing_sim</test_depend>
  <test_depend>pad_estimator</test_depend>
  <test_depend>rostest</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
