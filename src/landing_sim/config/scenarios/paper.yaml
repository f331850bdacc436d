# The reference paper's setup (reference/paper-uwb-vision-dynamic-landing-2017):
# tag36h11 id 0 of 0.38 m on a pad moving in a straight line at 0.3 m/s, 640x480
# camera with 94 deg horizontal field of view, vision at 8 Hz with 0.37 s system
# latency, UWB ranging at 10 Hz with 0.10 m noise from 6 anchors. The vehicle starts
# 9.8 m from the pad at 4 m height: the pad is outside the camera's 5.4 m footprint.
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
camera: {width: 640, height: 480, hfov_deg: 94, rate_hz: 8, latency_s: 0.37, noise_std: 2.0, mount_rpy_deg: [0, 0, 0]}
uwb:
  anchors: [[-10, -10, 0.2], [10, -10, 2.5], [10, 10, 0.2], [-10, 10, 2.5], [0, -12, 1.5], [0, 12, 1.0]]
  rate_hz: 10
  range_std: 0.10
  nlos_prob: 0.0
  nlos_bias: 0.0
  dropout_prob: 0.0
wind: {mean: [0, 0], gust_std: 0.0}
faults: []
