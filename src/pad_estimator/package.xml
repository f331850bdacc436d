<?xml version="1.0"?>
<package format="2">
  <name>pad_estimator</name>
  <version>0.1.0</version>
  <description>
    The one estimate of the landing pad relative to the vehicle: an interacting-multiple-model
    Kalman filter (constant velocity, Singer acceleration, sways, the pad's heading and turn)
    in a gravity-aligned frame that does not rotate with the vehicle, fusing tag poses at
    their capture stamps (latency compensation, out-of-sequence replay) with the vehicle's
    velocity. Publishes one LandingTarget message and each measurement's innovation.
    ROS-free core library plus a nodelet.
  </description>
  <maintainer email="landing@example.com">Landing stack maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>landing_common</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>geometry_msgs</depend>
  <depend>landing_msgs</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>roscpp</depend>
  <build_depend>tf2_eigen</build_depend>
  <depend>eigen</depend>

  <test_depend>rostest</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
