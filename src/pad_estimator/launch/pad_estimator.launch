<!-- pad_estimator: tag poses, UWB fixes, rangefinder and IMU -> pad_estimator/target, the
     one estimate landing_fsm flies by. Include it inside the vehicle namespace:
       <include file="$(find pad_estimator)/launch/pad_estimator.launch">
         <arg name="manager" value="landing_manager"/> <arg name="config" value="my.yaml"/>
       </include>
     landing_bringup's stack.launch includes it with the rest of the landing stack. -->
<launch>
  <arg name="manager" default="" doc="nodelet manager to load into; empty: a process of its own (pad_estimator_node)"/>
  <arg name="config" default="" doc="your overrides of config/pad_estimator.yaml, loaded after it; empty: the defaults"/>

  <node if="$(eval manager == '')" pkg="pad_estimator" type="pad_estimator_node"
        name="pad_estimator" output="screen">
    <rosparam command="load" file="$(find pad_estimator)/config/pad_estimator.yaml"/>
    <rosparam if="$(eval config != '')" command="load" file="$(arg config)"/>
  </node>
  <node unless="$(eval manager == '')" pkg="nodelet" type="nodelet" name="pad_estimator"
        args="load pad_estimator/PadEstimatorNodelet $(arg manager)" output="screen">
    <rosparam command="load" file="$(find pad_estimator)/config/pad_estimator.yaml"/>
    <rosparam if="$(eval config != '')" command="load" file="$(arg config)"/>
  </node>
</launch>
