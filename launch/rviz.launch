<!-- rviz for one vehicle: the committed config shows the camera with detections,
     tf, pad, anchors, trajectory and the UWB fix. Runs inside the vehicle's
     namespace (relative topics in the config) with its namespaced tf. -->
<launch>
  <arg name="ns" default="uav" doc="vehicle namespace"/>
  <arg name="fixed_frame" default="world" doc="world in simulation; uwb or map on a vehicle"/>
  <arg name="config" default="$(dirname)/config/landing.rviz"/>
  <group ns="$(arg ns)">
    <node pkg="rviz" type="rviz" name="rviz" args="-d $(arg config) -f $(arg fixed_frame)">
      <remap from="/tf" to="tf"/>
      <remap from="/tf_static" to="tf_static"/>
    </node>
  </group>
</launch>
