<!-- The landing stack on a real vehicle, next to the user's own mavros launch.
     Runs inside the vehicle namespace `ns`: the stack (stack.launch: uwb_localizer for the
     vehicle's UWB tag and, with pad_uwb:=true, a second instance for the pad's tag;
     tag_servo, pad_estimator and landing_fsm as nodelets in one manager), the remaps to
     the user's mavros and the camera mount as static tf.
     Camera driver and UWB driver are the user's: they must publish
     camera/image_raw + camera/camera_info and uwb/ranges (and pad/uwb/ranges) in `ns`.
     See docs/vehicle.md.

       roslaunch launch/vehicle.launch ns:=uav mavros:=/mavros
-->
<launch>
  <arg name="ns" default="uav" doc="vehicle namespace"/>
  <arg name="mavros" default="mavros" doc="namespace of mavros' topics and services (relative to ns, or absolute)"/>
  <arg name="config_dir" default="$(dirname)/config/vehicle" doc="the vehicle's overrides of the package parameter files"/>
  <arg name="pad_uwb" default="true" doc="localize the pad's own UWB tag (else set pad_estimator ~pad_static_position)"/>
  <arg name="pad_tag_height" default="0.0" doc="m, height of the pad's UWB tag in frame uwb"/>
  <arg name="controller" default="" doc="pid | visp_pbvs; empty: landing_fsm.yaml's (pid)"/>
  <arg name="auto_start" default="false" doc="start landing without the landing_fsm/start service"/>
  <!-- camera mount, base_link -> camera_link (m, rad); camera_link -> camera_optical_frame is the fixed downward-camera rotation -->
  <arg name="mount_x" default="0.0"/>
  <arg name="mount_y" default="0.0"/>
  <arg name="mount_z" default="-0.05"/>
  <arg name="mount_roll" default="0.0"/>
  <arg name="mount_pitch" default="0.0"/>
  <arg name="mount_yaw" default="0.0"/>
  <arg name="namespaced_tf" default="true" doc="tf in ns/tf instead of /tf, so that several vehicles share a roscore (rviz.launch and playback.launch expect it)"/>

  <group ns="$(arg ns)">
    <remap if="$(arg namespaced_tf)" from="/tf" to="tf"/>
    <remap if="$(arg namespaced_tf)" from="/tf_static" to="tf_static"/>
    <remap from="mavros/state" to="$(arg mavros)/state"/>
    <remap from="mavros/imu/data" to="$(arg mavros)/imu/data"/>
    <remap from="mavros/local_position/pose" to="$(arg mavros)/local_position/pose"/>
    <remap from="mavros/local_position/velocity_local" to="$(arg mavros)/local_position/velocity_local"/>
    <remap from="mavros/distance_sensor/rangefinder" to="$(arg mavros)/distance_sensor/rangefinder"/>
    <remap from="mavros/setpoint_velocity/cmd_vel" to="$(arg mavros)/setpoint_velocity/cmd_vel"/>
    <remap from="mavros/cmd/arming" to="$(arg mavros)/cmd/arming"/>
    <remap from="mavros/set_mode" to="$(arg mavros)/set_mode"/>

    <node pkg="tf2_ros" type="static_transform_publisher" name="camera_mount_tf"
          args="$(arg mount_x) $(arg mount_y) $(arg mount_z) $(arg mount_yaw) $(arg mount_pitch) $(arg mount_roll) base_link camera_link"/>
    <node pkg="tf2_ros" type="static_transform_publisher" name="camera_optical_tf"
          args="0 0 0 0.70710678 -0.70710678 0 0 camera_link camera_optical_frame"/>

    <include file="$(dirname)/stack.launch">
      <arg name="ns" value="$(arg ns)"/>
      <arg name="config_dir" value="$(arg config_dir)"/>
      <arg name="pad_uwb" value="$(arg pad_uwb)"/>
      <arg name="pad_tag_height" value="$(arg pad_tag_height)"/>
      <arg name="controller" value="$(arg controller)"/>
      <arg name="auto_start" value="$(arg auto_start)"/>
    </include>
  </group>
</launch>
