# The paper's moving pad in a 2.2 m/s mean wind with 1 m/s gusts (2 s correlation),
# and a less friendly radio environment: 5 % NLOS ranges (+0.3 m) and 2 % dropouts.
seed: 1
duration_s: 120
vehicle: {start: [-8.0, 6.0, 4.0], max_speed: 2.0, tau_s: 0.3, max_accel: 3.0}
platform: {motion: line, speed: 0.3, heading_deg: 0, height: 0.0, start: [-4.0, -3.0]}
tag: {family: tag36h11, id: 0, size: 0.38}
camera: {width: 640, height: 480, hfov_deg: 94, rate_hz: 8, latency_s: 0.37, noise_std: 2.0, mount_rpy_deg: [0, 0, 0]}
uwb:
  anchors: [[-10, -10, 0.2], [10, -10, 2.5], [10, 10, 0.2], [-10, 10, 2.5], [0, -12, 1.5], [0, 12, 1.0]]
  rate_hz: 10
  range_std: 0.10
  nlos_prob: 0.05
  nlos_bias: 0.3
  dropout_prob: 0.02
wind: {mean: [2.0, -1.0], gust_std: 1.0, gust_tau_s: 2.0}
faults: []
