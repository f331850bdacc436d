<!-- Software-in-the-loop landing: the simulator and the landing stack (stack.launch, the
     same as on the vehicle), inside the vehicle namespace `ns` (with its own tf topics, so
     that several vehicles can share a roscore). What the stack knows about the world
     (anchors, tag family, id, size, board, pad height) is derived from the scenario file by
     landing_sim's scenario_params (the simulator's parser).

       roslaunch launch/sitl.launch scenario:=/any/scenario.yaml rviz:=true real_time_factor:=1

     A second vehicle on the same roscore: ns:=uav2 clock:=false (its simulator follows
     the first one's /clock; give the first exit_on_result:=false so that the clock
     keeps running after its own landing).
-->
<launch>
  <arg name="scenario" default="$(find landing_sim)/config/scenarios/paper.yaml" doc="landing_sim scenario YAML"/>
  <arg name="seed" default="-1" doc="overrides the scenario's seed when >= 0"/>
  <arg name="ns" default="uav" doc="vehicle namespace"/>
  <arg name="rviz" default="false"/>
  <arg name="real_time_factor" default="0" doc="0 = as fast as possible (lockstep), 1 = real time"/>
  <arg name="clock" default="true" doc="this simulator owns /clock; false for a second vehicle on the same roscore (follows it, no lockstep)"/>
  <arg name="controller" default="" doc="pid | visp_pbvs; empty: landing_fsm.yaml's (pid)"/>
  <arg name="bag" default="" doc="record the run to this bag file when set"/>
  <arg name="record_images" default="false" doc="also record camera and debug images"/>
  <arg name="exit_on_result" default="true" doc="end the launch after the landing result"/>
  <arg name="config_dir" default="$(dirname)/config/sitl" doc="overrides of the packages' default parameter files"/>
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

    <!-- The stack as on the vehicle; camera intrinsics come from camera_info and the mount
         from the simulator's static tf. -->
    <include file="$(dirname)/stack.launch">
      <arg name="ns" value="$(arg ns)"/>
      <arg name="config_dir" value="$(arg config_dir)"/>
      <arg name="scenario" value="$(arg scenario)"/>
      <arg name="controller" value="$(arg controller)"/>
      <arg name="auto_start" value="true"/>
    </include>

    <arg name="recorded_images" value="$(eval 'camera/image_raw tag_servo/debug_image' if record_images else '')"/>
    <node if="$(eval bag != '')" pkg="rosbag" type="record" name="recorder"
          args="-O $(arg bag) tf tf_static sim/landing_result sim/markers landing_fsm/status pad_estimator/target pad_estimator/innovations tag_servo/pad_measurement tag_servo/detections uwb/pose pad/uwb/pose mavros/state mavros/local_position/pose mavros/local_position/velocity_local mavros/setpoint_velocity/cmd_vel mavros/imu/data mavros/distance_sensor/rangefinder uwb/ranges pad/uwb/ranges camera/camera_info $(arg recorded_images)"/>
  </group>

  <include if="$(arg rviz)" file="$(dirname)/rviz.launch">
    <arg name="ns" value="$(arg ns)"/>
  </include>
</launch>
