<!-- landing_fsm: pad_estimator/target + the autopilot's state -> velocity setpoints, the
     landing state machine. Include it inside the vehicle namespace:
       <include file="$(find landing_fsm)/launch/landing_fsm.launch">
         <arg name="manager" value="landing_manager"/> <arg name="config" value="my.yaml"/>
       </include>
     landing_bringup's stack.launch includes it with the rest of the landing stack. -->
<launch>
  <arg name="manager" default="" doc="nodelet manager to load into; empty: a process of its own (landing_fsm_node)"/>
  <arg name="config" default="" doc="your overrides of config/landing_fsm.yaml, loaded after it; empty: the defaults"/>
  <arg name="auto_start" default="false" doc="start landing without the landing_fsm/start service"/>
  <arg name="controller" default="" doc="pid | visp_pbvs, overrides the config's ~controller; empty: the config's"/>

  <node if="$(eval manager == '')" pkg="landing_fsm" type="landing_fsm_node" name="landing_fsm"
        output="screen">
    <rosparam command="load" file="$(find landing_fsm)/config/landing_fsm.yaml"/>
    <rosparam if="$(eval config != '')" command="load" file="$(arg config)"/>
    <param name="auto_start" value="$(arg auto_start)"/>
    <param if="$(eval controller != '')" name="controller" value="$(arg controller)"/>
  </node>
  <node unless="$(eval manager == '')" pkg="nodelet" type="nodelet" name="landing_fsm"
        args="load landing_fsm/LandingFsmNodelet $(arg manager)" output="screen">
    <rosparam command="load" file="$(find landing_fsm)/config/landing_fsm.yaml"/>
    <rosparam if="$(eval config != '')" command="load" file="$(arg config)"/>
    <param name="auto_start" value="$(arg auto_start)"/>
    <param if="$(eval controller != '')" name="controller" value="$(arg controller)"/>
  </node>
</launch>
