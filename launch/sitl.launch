<!-- Software-in-the-loop landing: the simulator, the vehicle's and the pad's
     uwb_localizer, and tag_servo + pad_estimator + landing_fsm as nodelets in one manager, all inside
     the vehicle namespace `ns` (with its own tf topics, so that several vehicles can
     share a roscore). What the stack knows about the world (anchors, tag family, id,
     size, board) is derived from the scenario file by landing_sim's scenario_params (the simulator's parser); camera
     intrinsics come from camera_info and the mount from the simulator's static tf.

       roslaunch launch/sitl.launch scenario:=/any/scenario.yaml rviz:=true real_time_factor:=1

     A second vehicle on the same roscore: ns:=uav2 clock:=false (its simulator follows
     the first one's /clock; give the first exit_on_result:=false so that the clock
     keeps running after its own landing).
-->
<launch>
  <arg name="scenario" default="$(dirname)/config/scenarios/paper.yaml" doc="landing_sim scenario YAML"/>
  <arg name="seed" default="-1" doc="overrides the scenario's seed when >= 0"/>
  <arg name="ns" default="uav" doc="vehicle namespace"/>
  <arg name="rviz" default="false"/>
  <arg name="real_time_factor" default="0" doc="0 = as fast as possible (lockstep), 1 = real time"/>
  <arg name="clock" default="true" doc="this simulator owns /clock; false for a second vehicle on the same roscore (follows it, no lockstep)"/>
  <arg name="controller" default="pid" doc="pid | visp_pbvs"/>
  <arg name="bag" default="" doc="record the run to this bag file when set"/>
  <arg name="record_images" default="false" doc="also record camera and debug images"/>
  <arg name="exit_on_result" default="true" doc="end the launch after the landing result"/>
  <arg name="config_dir" default="$(dirname)/config/sitl" doc="overrides of the packages' default parameter files"/>
  <arg name="params" value="rosrun landing_sim scenario_params $(arg scenario)"/>
  <arg name="recorder" value="$(eval 1 if bag != '' else 0)"/>
  <arg name="stack_and_recorder" value="$(eval 1 + recorder)"/>
  <arg name="camera_subscribers" value="$(eval 1 + (recorder if record_images else 0))"/>

  <param name="/use_sim_time" value="true"/>

  <group ns="$(arg ns)">
    <remap from="/tf" to="tf"/>
    <remap from="/tf_static" to="tf_static"/>

    <node pkg="landing_sim" type="landing_sim_node" name="landing_sim" output="screen"
          required="$(arg exit_on_result)">
      <rosparam command="load" file="$(find landing_sim)/config/landing_sim.yaml"/>
      <param name="scenario" value="$(arg scenario)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="real_time_factor" value="$(arg real_time_factor)"/>
      <param name="publish_clock" value="$(arg clock)"/>
      <param name="exit_on_result" value="$(arg exit_on_result)"/>
      <!-- A whole lockstep trial can be shorter than the start-up of the other nodes:
           hold the clock until the stack (uwb_localizer, pad/uwb_localizer, tag_servo,
           landing_fsm) and the recorder are connected. -->
      <rosparam param="wait_for_subscribers" subst_value="true">
        {uwb/ranges: $(arg stack_and_recorder), pad/uwb/ranges: $(arg stack_and_recorder),
         mavros/state: $(arg stack_and_recorder), camera/image_raw: $(arg camera_subscribers),
         sim/landing_result: $(arg recorder)}
      </rosparam>
    </node>

    <node pkg="uwb_localizer" type="uwb_localizer_node" name="uwb_localizer">
      <rosparam command="load" file="$(find uwb_localizer)/config/uwb_localizer.yaml"/>
      <rosparam command="load" file="$(arg config_dir)/uwb_localizer.yaml"/>
      <param name="anchors" type="yaml" command="$(arg params) anchors"/>
    </node>
    <group ns="pad">
      <node pkg="uwb_localizer" type="uwb_localizer_node" name="uwb_localizer">
        <rosparam command="load" file="$(find uwb_localizer)/config/uwb_localizer.yaml"/>
      <rosparam command="load" file="$(arg config_dir)/uwb_localizer.yaml"/>
        <param name="anchors" type="yaml" command="$(arg params) anchors"/>
        <!-- The pad's UWB tag rides at the platform's height: fused as a measurement, it
             decides the side of the anchors' plane; a tie goes to the pad's last fix (a pad
             on the ground may be below tripod anchors). -->
        <param name="static_height_prior" type="yaml" command="$(arg params) pad_height"/>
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
      <param name="tag_family" type="yaml" command="$(arg params) tag_family"/>
      <param name="tag_id" type="yaml" command="$(arg params) tag_id"/>
      <param name="tag_size" type="yaml" command="$(arg params) tag_size"/>
      <param name="board_file" type="yaml" command="$(arg params) board_file"/>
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
      <param name="auto_start" value="true"/>
      <param name="controller" value="$(arg controller)"/>
    </node>

    <arg name="recorded_images" value="$(eval 'camera/image_raw tag_servo/debug_image' if record_images else '')"/>
    <node if="$(eval bag != '')" pkg="rosbag" type="record" name="recorder"
          args="-O $(arg bag) tf tf_static sim/landing_result sim/markers landing_fsm/status pad_estimator/target pad_estimator/innovations tag_servo/pad_measurement tag_servo/detections uwb/pose pad/uwb/pose mavros/state mavros/local_position/pose mavros/local_position/velocity_local mavros/setpoint_velocity/cmd_vel mavros/imu/data mavros/distance_sensor/rangefinder uwb/ranges pad/uwb/ranges camera/camera_info $(arg recorded_images)"/>
  </group>

  <include if="$(arg rviz)" file="$(dirname)/rviz.launch">
    <arg name="ns" value="$(arg ns)"/>
  </include>
</launch>
