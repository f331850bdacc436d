<!-- Replays a recorded flight (camera, IMU, UWB, mavros topics; e.g. a bag from
     `make demo` or from the vehicle) through uwb_localizer and tag_servo in simulated
     time, so that estimates can be re-run with other parameters and compared offline.
     The recorded estimator outputs are not played, and recorded tf goes through a
     filter that drops the transforms tag_servo publishes again.

       roslaunch launch/playback.launch bag:=/path/flight.bag [ns:=uav] [rate:=1] [rviz:=true] [out:=rerun.bag]

     A bag whose recorder fell behind (loaded computer, lockstep simulator) replays its
     messages off the clock: re-time it with `rosrun landing_bringup bag_align_clock`
     first (docs/vehicle.md, section 5).
-->
<launch>
  <arg name="bag" doc="recorded bag (absolute path)"/>
  <arg name="ns" default="uav" doc="namespace the bag's topics were recorded in"/>
  <arg name="rate" default="1.0" doc="playback rate"/>
  <arg name="start" default="0" doc="s into the bag to start at"/>
  <arg name="rviz" default="false"/>
  <arg name="out" default="" doc="record the re-run estimates to this bag when set"/>
  <arg name="scenario" default="" doc="for a simulator bag: take anchors and tag from this scenario instead"/>
  <!-- A replay reproduces a flight only with the parameters it was flown with: a simulator
       bag (scenario set) was flown with sitl.launch's config/sitl, a vehicle's with
       vehicle.launch's config/vehicle. They differ where it shows: config/vehicle breaks a
       tie of the anchors' two mirror minima by the last fix (plane_side either),
       config/sitl by the half-space above them, and a replay with the wrong set moved a
       low fix 1.1 m across the anchors' plane. -->
  <arg name="recorded_with" value="$(eval 'sitl' if scenario else 'vehicle')"/>
  <arg name="config_dir" default="$(dirname)/config/$(arg recorded_with)" doc="parameter overrides the flight was flown with: config/sitl for a simulator bag (scenario set), config/vehicle otherwise"/>
  <arg name="pad_tag_height" default="0.0" doc="m, height of the pad's UWB tag in frame uwb (as vehicle.launch's; a simulator bag's scenario gives its own)"/>
  <arg name="params" value="rosrun landing_sim scenario_params $(arg scenario)"/>

  <param name="/use_sim_time" value="true"/>
  <group ns="$(arg ns)">
    <remap from="/tf" to="tf"/>
    <remap from="/tf_static" to="tf_static"/>

    <node pkg="rosbag" type="play" name="player" required="true"
          args="--clock --quiet -d 2 -r $(arg rate) -s $(arg start) $(arg bag) --topics tf tf_static camera/image_raw camera/camera_info mavros/imu/data mavros/local_position/pose mavros/local_position/velocity_local mavros/state mavros/distance_sensor/rangefinder uwb/ranges pad/uwb/ranges">
      <remap from="tf" to="tf_recorded"/>
      <remap from="clock" to="/clock"/>  <!-- rosbag play publishes a relative clock -->
    </node>
    <node pkg="landing_bringup" type="tf_relay_filter" name="tf_relay_filter">
      <remap from="tf_in" to="tf_recorded"/>
    </node>

    <node pkg="uwb_localizer" type="uwb_localizer_node" name="uwb_localizer">
      <rosparam command="load" file="$(find uwb_localizer)/config/uwb_localizer.yaml"/>
      <rosparam command="load" file="$(arg config_dir)/uwb_localizer.yaml"/>
      <param if="$(eval scenario != '')" name="anchors" type="yaml" command="$(arg params) anchors"/>
    </node>
    <group ns="pad">
      <node pkg="uwb_localizer" type="uwb_localizer_node" name="uwb_localizer">
        <rosparam command="load" file="$(find uwb_localizer)/config/uwb_localizer.yaml"/>
        <rosparam command="load" file="$(arg config_dir)/uwb_localizer.yaml"/>
        <param if="$(eval scenario != '')" name="anchors" type="yaml" command="$(arg params) anchors"/>
        <!-- The pad's UWB tag rides at the platform's height: fused as a measurement, it
             decides the side of the anchors' plane; a tie goes to the pad's last fix (a pad
             on the ground may be below tripod anchors). -->
        <param if="$(eval scenario != '')" name="static_height_prior" type="yaml" command="$(arg params) pad_height"/>
        <param unless="$(eval scenario != '')" name="static_height_prior" value="$(arg pad_tag_height)"/>
        <param name="plane_side" value="either"/>
      </node>
    </group>

    <node pkg="nodelet" type="nodelet" name="landing_manager" args="manager"/>
    <node pkg="nodelet" type="nodelet" name="tag_servo"
          args="load tag_servo/TagServoNodelet landing_manager" output="screen">
      <rosparam command="load" file="$(find tag_servo)/config/tag_servo.yaml"/>
      <rosparam command="load" file="$(arg config_dir)/tag_servo.yaml"/>
      <param if="$(eval scenario != '')" name="tag_family" type="yaml" command="$(arg params) tag_family"/>
      <param if="$(eval scenario != '')" name="tag_id" type="yaml" command="$(arg params) tag_id"/>
      <param if="$(eval scenario != '')" name="tag_size" type="yaml" command="$(arg params) tag_size"/>
      <param if="$(eval scenario != '')" name="board_file" type="yaml" command="$(arg params) board_file"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="pad_estimator"
          args="load pad_estimator/PadEstimatorNodelet landing_manager" output="screen">
      <rosparam command="load" file="$(find pad_estimator)/config/pad_estimator.yaml"/>
      <rosparam command="load" file="$(arg config_dir)/pad_estimator.yaml"/>
    </node>

    <node if="$(eval out != '')" pkg="rosbag" type="record" name="recorder"
          args="-O $(arg out) tf pad_estimator/target pad_estimator/innovations tag_servo/pad_measurement tag_servo/detections uwb/pose pad/uwb/pose"/>
  </group>

  <include if="$(arg rviz)" file="$(dirname)/rviz.launch">
    <arg name="ns" value="$(arg ns)"/>
  </include>
</launch>
