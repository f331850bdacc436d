<library path="lib/libtag_servo_nodelet">
  <class name="tag_servo/TagServoNodelet" type="tag_servo::TagServoNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Detects the landing board's AprilTags, estimates the pad pose and publishes the
      latency-compensated filtered landing target.
    </description>
  </class>
</library>
