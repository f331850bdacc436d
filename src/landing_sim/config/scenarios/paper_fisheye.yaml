# The paper's setup (paper.yaml) seen through a fisheye lens, as a 94 deg camera really is:
# an equidistant lens (sensor_msgs/CameraInfo "equidistant", OpenCV's fisheye model) whose
# image spans the same 94 deg across 640 px. The ideal equidistant lens puts a ray at angle
# theta from the axis at f theta from the centre, so f = 320 px / 47 deg = 390 px, which a
# pinhole of hfov_deg 78.7 has ((640 / 2) / tan(39.35 deg) = 390 px). The k1..k4 terms are a
# few percent, the size OpenCV's fisheye calibration reports for wide M12 lenses; camera_info
# publishes them exactly (no calibration error here: that is another scenario's).
seed: 1
duration_s: 120
vehicle: {start: [-8.0, 6.0, 4.0], max_speed: 2.0, tau_s: 0.3, max_accel: 3.0}
platform:
  motion: line
  speed: 0.3
  heading_deg: 0
  height: 0.0
  start: [-4.0, -3.0]
tag: {family: tag36h11, id: 0, size: 0.38}
camera:
  width: 640
  height: 480
  hfov_deg: 78.7
  distortion_model: equidistant
  distortion: [0.02, -0.005, 0.001, 0.0]
  rate_hz: 8
  latency_s: 0.37
  noise_std: 2.0
  mount_rpy_deg: [0, 0, 0]
uwb:
  anchors: [[-10, -10, 0.2], [10, -10, 2.5], [10, 10, 0.2], [-10, 10, 2.5], [0, -12, 1.5], [0, 12, 1.0]]
  rate_hz: 10
  range_std: 0.10
  nlos_prob: 0.0
  nlos_bias: 0.0
  dropout_prob: 0.0
wind: {mean: [0, 0], gust_std: 0.0}
faults: []
