<!-- The landing state machine. In the vehicle namespace:
       roslaunch landing_fsm landing_fsm.launch manager:=vehicle_manager
     manager empty: runs standalone (landing_fsm_node). -->
<launch>
  <arg name="manager" default=""/>
  <arg name="config" default="$(find landing_fsm)/config/landing_fsm.yaml"/>
  <arg name="auto_start" default="false"/>

  <node if="$(eval manager == '')" pkg="landing_fsm" type="landing_fsm_node" name="landing_fsm"
        output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="auto_start" value="$(arg auto_start)"/>
  </node>
  <node unless="$(eval manager == '')" pkg="nodelet" type="nodelet" name="landing_fsm"
        args="load landing_fsm/LandingFsmNodelet $(arg manager)" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="auto_start" value="$(arg auto_start)"/>
  </node>
</launch>
