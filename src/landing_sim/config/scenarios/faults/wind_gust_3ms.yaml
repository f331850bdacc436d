# Fault campaign (make faults): the paper's setup with one fault.
# A 3 m/s side gust for 3 s during the descent.
seed: 1
duration_s: 45
vehicle: {start: [-8.0, 6.0, 4.0], max_speed: 2.0, tau_s: 0.3, max_accel: 3.0}
platform: {motion: line, speed: 0.3, heading_deg: 0, height: 0.0, start: [-4.0, -3.0]}
tag: {family: tag36h11, id: 0, size: 0.38}
camera: {width: 640, height: 480, hfov_deg: 94, rate_hz: 8, latency_s: 0.37, noise_std: 2.0, mount_rpy_deg: [0, 0, 0]}
uwb:
  anchors: [[-10, -10, 0.2], [10, -10, 2.5], [10, 10, 0.2], [-10, 10, 2.5], [0, -12, 1.5], [0, 12, 1.0]]
  rate_hz: 10
  range_std: 0.10
wind: {mean: [0, 0], gust_std: 0.0}
faults:
  - {kind: wind_gust, at_height: 1.6, duration_s: 3, velocity: [0.0, 3.0]}
