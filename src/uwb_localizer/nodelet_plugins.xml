<library path="lib/libuwb_localizer_nodelet">
  <class name="uwb_localizer/UwbLocalizerNodelet" type="uwb_localizer::UwbLocalizerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      UWB multilateration: uwb/ranges (and the height_prior rangefinder) -> uwb/pose, the
      same code as uwb_localizer_node.
    </description>
  </class>
</library>
