<!-- The landing stack, one block for every way it runs: on the vehicle (vehicle.launch),
     in software-in-the-loop (sitl.launch) and in a replay (playback.launch), each of which
     keeps only what differs. Built from the packages' own launch files:
       uwb_localizer   uwb/ranges (+ rangefinder height) -> uwb/pose; pad/uwb/ranges -> pad/uwb/pose
       tag_servo       camera/image_raw -> tag_servo/detections, tag_servo/pad_measurement
       pad_estimator   all of them + IMU + velocity -> pad_estimator/target
       landing_fsm     pad_estimator/target + mavros state -> mavros/setpoint_velocity/cmd_vel
     All of them are nodelets in one manager (zero-copy images, one process).

     Include it inside the vehicle namespace, after the remaps to the user's mavros:
       <include file="$(dirname)/stack.launch">
         <arg name="ns" value="$(arg ns)"/> <arg name="config_dir" value="..."/>
       </include>
-->
<launch>
  <arg name="config_dir" doc="directory of overrides of the packages' parameter files: uwb_localizer.yaml, tag_servo.yaml, pad_estimator.yaml, landing_fsm.yaml"/>
  <arg name="scenario" default="" doc="a landing_sim scenario: anchors, tag and board, pad height from it (landing_sim scenario_params) over config_dir's"/>
  <arg name="pad_uwb" default="true" doc="localize the pad's own UWB tag (else set pad_estimator ~pad_static_position)"/>
  <arg name="pad_tag_height" default="0.0" doc="m, height of the pad's UWB tag in frame uwb (a scenario gives its own)"/>
  <arg name="fsm" default="true" doc="run landing_fsm; false: the estimators alone (a replay commands nothing)"/>
  <arg name="controller" default="" doc="pid | visp_pbvs; empty: landing_fsm.yaml's"/>
  <arg name="auto_start" default="false" doc="start landing without the landing_fsm/start service"/>
  <arg name="ns" doc="the namespace this is included in (the vehicle's): the nodelets, the pad's uwb_localizer one namespace down among them, find the manager by its absolute name"/>
  <arg name="manager" default="landing_manager" doc="name of the nodelet manager this starts"/>
  <arg name="manager_path" value="/$(arg ns)/$(arg manager)"/>
  <arg name="params" value="rosrun landing_sim scenario_params $(arg scenario)"/>

  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen">
    <param name="num_worker_threads" value="4"/>
  </node>

  <!-- The vehicle's fix fuses the rangefinder's height (it resolves the weak z of nearly
       coplanar anchors); the pad's, the pad tag's fixed height. -->
  <include file="$(find uwb_localizer)/launch/uwb_localizer.launch">
    <arg name="manager" value="$(arg manager_path)"/>
    <arg name="config" value="$(arg config_dir)/uwb_localizer.yaml"/>
    <arg name="pad" value="$(arg pad_uwb)"/>
    <arg name="pad_height" value="$(arg pad_tag_height)"/>
  </include>
  <include file="$(find tag_servo)/launch/tag_servo.launch">
    <arg name="manager" value="$(arg manager_path)"/>
    <arg name="config" value="$(arg config_dir)/tag_servo.yaml"/>
  </include>
  <include file="$(find pad_estimator)/launch/pad_estimator.launch">
    <arg name="manager" value="$(arg manager_path)"/>
    <arg name="config" value="$(arg config_dir)/pad_estimator.yaml"/>
  </include>
  <include if="$(arg fsm)" file="$(find landing_fsm)/launch/landing_fsm.launch">
    <arg name="manager" value="$(arg manager_path)"/>
    <arg name="config" value="$(arg config_dir)/landing_fsm.yaml"/>
    <arg name="auto_start" value="$(arg auto_start)"/>
    <arg name="controller" value="$(arg controller)"/>
  </include>

  <!-- A simulated world: what the stack knows of it comes from the scenario, read by the
       simulator's own parser (set after the nodes' files: the last value set wins). -->
  <group if="$(eval scenario != '')">
    <param name="uwb_localizer/anchors" type="yaml" command="$(arg params) anchors"/>
    <param if="$(arg pad_uwb)" name="pad/uwb_localizer/anchors" type="yaml" command="$(arg params) anchors"/>
    <param if="$(arg pad_uwb)" name="pad/uwb_localizer/static_height_prior" type="yaml" command="$(arg params) pad_height"/>
    <param name="tag_servo/tag_family" type="yaml" command="$(arg params) tag_family"/>
    <param name="tag_servo/tag_id" type="yaml" command="$(arg params) tag_id"/>
    <param name="tag_servo/tag_size" type="yaml" command="$(arg params) tag_size"/>
    <param name="tag_servo/board_file" type="yaml" command="$(arg params) board_file"/>
  </group>
</launch>
