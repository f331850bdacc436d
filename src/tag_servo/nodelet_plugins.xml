<library path="lib/libtag_servo_nodelet">
  <class name="tag_servo/TagServoNodelet" type="tag_servo::TagServoNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Detects the landing board's AprilTags, estimates the pad's pose and publishes it in
      the level frame (tag_servo/pad_measurement) for pad_estimator.
    </description>
  </class>
</library>
