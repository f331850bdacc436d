<!-- One localizer for the vehicle's tag (uwb/ranges -> uwb/pose) and, with pad:=true, a second
     instance in namespace `pad` for the landing pad's tag (pad/uwb/ranges -> pad/uwb/pose).
     Include it inside the vehicle namespace. The vehicle instance fuses the rangefinder's
     height; the pad instance the fixed pad_height. -->
<launch>
  <arg name="config" default="" doc="your overrides of config/uwb_localizer.yaml, with the surveyed ~anchors, loaded after it (empty: set ~anchors otherwise; the node refuses to start without them)"/>
  <arg name="pad" default="false" />
  <arg name="manager" default="" doc="nodelet manager to load into, an absolute name (/ns/manager: the pad's instance is one namespace down); empty: processes of their own (uwb_localizer_node)" />
  <arg name="height_prior" default="mavros/distance_sensor/rangefinder" />
  <!-- z of the pad's UWB tag in frame uwb, m; empty = no static prior. -->
  <arg name="pad_height" default="" />

  <arg name="node_type" value="$(eval 'uwb_localizer_node' if manager == '' else 'nodelet')" />
  <arg name="node_pkg" value="$(eval 'uwb_localizer' if manager == '' else 'nodelet')" />
  <arg name="load" value="$(eval '' if manager == '' else 'load uwb_localizer/UwbLocalizerNodelet ' + manager)" />

  <node pkg="$(arg node_pkg)" type="$(arg node_type)" name="uwb_localizer" args="$(arg load)">
    <rosparam command="load" file="$(find uwb_localizer)/config/uwb_localizer.yaml" />
    <rosparam if="$(eval config != '')" command="load" file="$(arg config)" />
    <remap from="height_prior" to="$(arg height_prior)" />
  </node>

  <group ns="pad" if="$(arg pad)">
    <node pkg="$(arg node_pkg)" type="$(arg node_type)" name="uwb_localizer" args="$(arg load)">
      <rosparam command="load" file="$(find uwb_localizer)/config/uwb_localizer.yaml" />
      <rosparam if="$(eval config != '')" command="load" file="$(arg config)" />
      <param if="$(eval pad_height != '')" name="static_height_prior" type="double"
             value="$(arg pad_height)" />
      <!-- A pad on the ground may be below the anchors' plane: a tie goes to its last fix. -->
      <param name="plane_side" value="either" />
    </node>
  </group>
</launch>
