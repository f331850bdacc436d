<library path="lib/libpad_estimator_nodelet">
  <class name="pad_estimator/PadEstimatorNodelet" type="pad_estimator::PadEstimatorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Fuses tag_servo's pad poses with the vehicle's velocity into the one estimate of the
      landing pad (pad_estimator/target) and publishes each measurement's innovation.
    </description>
  </class>
</library>
