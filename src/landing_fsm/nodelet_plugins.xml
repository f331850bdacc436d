<library path="lib/liblanding_fsm_nodelet">
  <class name="landing_fsm/LandingFsmNodelet" type="landing_fsm::LandingFsmNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Landing state machine: streams mavros/setpoint_velocity/cmd_vel from a timer,
      drives the OFFBOARD handshake, publishes landing_fsm/status.
    </description>
  </class>
</library>
