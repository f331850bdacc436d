# A short hover-and-approach over a static pad, recorded (with images) by the playback
# test and replayed through the estimators. 12 s are enough to acquire the tag; the
# trial itself ends in a timeout, which the test does not care about.
seed: 3
duration_s: 12
vehicle: {start: [-1.5, 1.0, 3.0], max_speed: 2.0, tau_s: 0.3, max_accel: 3.0}
platform: {motion: static, heading_deg: 0, height: 0.0, start: [0.0, 0.0]}
tag: {family: tag36h11, id: 0, size: 0.38}
camera: {width: 320, height: 240, hfov_deg: 94, rate_hz: 8, latency_s: 0.37, noise_std: 2.0, mount_rpy_deg: [0, 0, 0]}
uwb:
  anchors: [[-10, -10, 0.2], [10, -10, 2.5], [10, 10, 0.2], [-10, 10, 2.5], [0, -12, 1.5], [0, 12, 1.0]]
  rate_hz: 10
  range_std: 0.10
wind: {mean: [0, 0], gust_std: 0.0}
faults: []
