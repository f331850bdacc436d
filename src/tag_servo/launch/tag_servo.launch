<!-- tag_servo: camera image -> tag detections and the pad's pose (tag_servo/pad_measurement).
     Include it inside the vehicle namespace:
       <include file="$(find tag_servo)/launch/tag_servo.launch">
         <arg name="manager" value="landing_manager"/> <arg name="config" value="my.yaml"/>
       </include>
     landing_bringup's stack.launch includes it with the rest of the landing stack. -->
<launch>
  <arg name="manager" default="" doc="nodelet manager to load into; empty: a process of its own (tag_servo_node)"/>
  <arg name="config" default="" doc="your overrides of config/tag_servo.yaml (tag, board, camera frames), loaded after it; empty: the defaults"/>

  <node if="$(eval manager == '')" pkg="tag_servo" type="tag_servo_node" name="tag_servo"
        output="screen">
    <rosparam command="load" file="$(find tag_servo)/config/tag_servo.yaml"/>
    <rosparam if="$(eval config != '')" command="load" file="$(arg config)"/>
  </node>
  <node unless="$(eval manager == '')" pkg="nodelet" type="nodelet" name="tag_servo"
        args="load tag_servo/TagServoNodelet $(arg manager)" output="screen">
    <rosparam command="load" file="$(find tag_servo)/config/tag_servo.yaml"/>
    <rosparam if="$(eval config != '')" command="load" file="$(arg config)"/>
  </node>
</launch>
