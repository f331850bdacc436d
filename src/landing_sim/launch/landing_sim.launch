<launch>
  <!-- The simulator alone, in a vehicle namespace. The whole stack: launch/sitl.launch. -->
  <arg name="ns" default="uav1"/>
  <arg name="scenario" default="$(find landing_sim)/config/scenarios/paper.yaml" doc="scenario YAML file (absolute path); the package's config/scenarios/ holds the shipped ones"/>
  <arg name="seed" default="-1"/>
  <arg name="real_time_factor" default="0.0"/>
  <arg name="exit_on_result" default="true"/>
  <param name="/use_sim_time" value="true"/>
  <group ns="$(arg ns)">
    <node pkg="landing_sim" type="landing_sim_node" name="landing_sim" output="screen"
          required="$(arg exit_on_result)">
      <rosparam command="load" file="$(find landing_sim)/config/landing_sim.yaml"/>
      <param name="scenario" value="$(arg scenario)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="real_time_factor" value="$(arg real_time_factor)"/>
      <param name="exit_on_result" value="$(arg exit_on_result)"/>
    </node>
  </group>
</launch>
