<?xml version="1.0"?>
<package format="2">
  <name>landing_geometry</name>
  <version>0.1.0</version>
  <description>
    The geometry every package of the landing stack shares, ROS-free and kept once: the
    landing board (its tags, the pad frame and each tag's frame in it, the printed outline
    with each family's white border, the pad's top) and its one YAML schema, read by
    tag_servo and by the simulator's scenarios; the camera (pinhole and distortion, from
    camera_info or a field of view); the frame conventions (mount, optical frame); and
    their ViSP forms (a header; its user brings ViSP).
  </description>
  <maintainer email="landing@example.com">Landing stack maintainers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
</package>
