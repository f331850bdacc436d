<!-- Replays a recorded flight (camera, IMU, UWB, mavros topics; e.g. a bag from
     `make demo` or from the vehicle) through the stack's estimators (stack.launch without
     landing_fsm: uwb_localizer, tag_servo, pad_estimator) in simulated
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

    <!-- The stack without landing_fsm: a replay estimates, it commands nothing. -->
    <include file="$(dirname)/stack.launch">
      <arg name="ns" value="$(arg ns)"/>
      <arg name="config_dir" value="$(arg config_dir)"/>
      <arg name="scenario" value="$(arg scenario)"/>
      <arg name="pad_tag_height" value="$(arg pad_tag_height)"/>
      <arg name="fsm" value="false"/>
    </include>

    <node if="$(eval out != '')" pkg="rosbag" type="record" name="recorder"
          args="-O $(arg out) tf pad_estimator/target pad_estimator/innovations tag_servo/pad_measurement tag_servo/detections uwb/pose pad/uwb/pose"/>
  </group>

  <include if="$(arg rviz)" file="$(dirname)/rviz.launch">
    <arg name="ns" value="$(arg ns)"/>
  </include>
</launch>
