<!-- The landing stack on a real vehicle, next to the user's own mavros launch.
     Runs inside the vehicle namespace `ns`: uwb_localizer for the vehicle's UWB tag
     (and, with pad_uwb:=true, a second instance for the pad's tag), tag_servo, pad_estimator and
     landing_fsm as nodelets in one manager, and the camera mount as static tf.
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
  <arg name="controller" default="pid" doc="pid | visp_pbvs"/>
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

    <!-- The rangefinder resolves the weak z of nearly coplanar anchors. -->
    <node pkg="uwb_localizer" type="uwb_localizer_node" name="uwb_localizer">
      <rosparam command="load" file="$(find uwb_localizer)/config/uwb_localizer.yaml"/>
      <rosparam command="load" file="$(arg config_dir)/uwb_localizer.yaml"/>
      <remap from="height_prior" to="mavros/distance_sensor/rangefinder"/>
    </node>
    <group if="$(arg pad_uwb)" ns="pad">
      <node pkg="uwb_localizer" type="uwb_localizer_node" name="uwb_localizer">
        <rosparam command="load" file="$(find uwb_localizer)/config/uwb_localizer.yaml"/>
        <rosparam command="load" file="$(arg config_dir)/uwb_localizer.yaml"/>
        <param name="static_height_prior" value="$(arg pad_tag_height)"/>
        <!-- The pad may be on either side of the anchors' plane (ground level, anchors on
             tripods): a tie goes to its last fix. -->
        <param name="plane_side" value="either"/>
      </node>
    </group>

    <node pkg="nodelet" type="nodelet" name="landing_manager" args="manager" output="screen">
      <param name="num_worker_threads" value="4"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="tag_servo"
          args="load tag_servo/TagServoNodelet landing_manager" output="screen">
      <rosparam command="load" file="$(find tag_servo)/config/tag_servo.yaml"/>
      <rosparam command="load" file="$(arg config_dir)/tag_servo.yaml"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="pad_estimator"
          args="load pad_estimator/PadEstimatorNodelet landing_manager" output="screen">
      <rosparam command="load" file="$(find pad_estimator)/config/pad_estimator.yaml"/>
      <rosparam command="load" file="$(arg config_dir)/pad_estimator.yaml"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="landing_fsm"
          args="load landing_fsm/LandingFsmNodelet landing_manager" output="screen">
      <rosparam command="load" file="$(find landing_fsm)/config/landing_fsm.yaml"/>
      <rosparam command="load" file="$(arg config_dir)/landing_fsm.yaml"/>
      <param name="auto_start" value="$(arg auto_start)"/>
      <param name="controller" value="$(arg controller)"/>
    </node>
  </group>
</launch>
