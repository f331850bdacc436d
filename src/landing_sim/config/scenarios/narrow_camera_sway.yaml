# A user's setup (issue 11): a 1280x720 camera of 70 deg hfov at 15 Hz, a single 0.5 m tag
# on a pad raised 0.4 m, swaying sideways while it drives, light wind, some NLOS. The tag
# fits the 70 deg view whole only above ~1.1 m: a loss below that is expected, not a failure.
seed: 1
duration_s: 120
vehicle: {start: [-8.0, 6.0, 4.0], max_speed: 2.0, tau_s: 0.3, max_accel: 3.0}
platform: {motion: sine, speed: 0.3, heading_deg: 0, amplitude: 0.5, period_s: 10.0, height: 0.4, start: [-4.0, -3.0]}
tag: {family: tag36h11, id: 0, size: 0.5}
camera: {width: 1280, height: 720, hfov_deg: 70, rate_hz: 15, latency_s: 0.2, noise_std: 2.0, mount_rpy_deg: [0, 0, 0]}
uwb:
  anchors: [[-10, -10, 0.2], [10, -10, 2.5], [10, 10, 0.2], [-10, 10, 2.5], [0, -12, 1.5], [0, 12, 1.0]]
  rate_hz: 10
  range_std: 0.10
  nlos_prob: 0.05
  nlos_bias: 0.5
  dropout_prob: 0.02
wind: {mean: [0.5, 0.3], gust_std: 0.2}
faults: []
