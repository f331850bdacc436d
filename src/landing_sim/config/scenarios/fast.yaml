# The paper's open problem: a pad five times faster (1.5 m/s) on a curve, a circle
# of 10 m radius (centre (0, 2), inside the anchors), turning at 8.6 deg/s.
seed: 1
duration_s: 120
vehicle: {start: [-8.0, 6.0, 4.0], max_speed: 3.0, tau_s: 0.3, max_accel: 4.0}
platform:
  motion: circle
  speed: 1.5
  heading_deg: 0
  radius: 10.0
  height: 0.0
  start: [0.0, -8.0]
tag: {family: tag36h11, id: 0, size: 0.38}
camera: {width: 640, height: 480, hfov_deg: 94, rate_hz: 8, latency_s: 0.37, noise_std: 2.0, mount_rpy_deg: [0, 0, 0]}
uwb:
  anchors: [[-10, -10, 0.2], [10, -10, 2.5], [10, 10, 0.2], [-10, 10, 2.5], [0, -12, 1.5], [0, 12, 1.0]]
  rate_hz: 10
  range_std: 0.10
wind: {mean: [0, 0], gust_std: 0.0}
faults: []
