seed: 7
duration_s: 60
tag:
  family: tag36h11
  id: 0
  size: 0.38
  board:
    - {id: 1, size: 0.08, x: 0.25, y: 0.25}
    - {id: 2, size: 0.04, x: -0.25, y: 0.25}
platform: {motion: circle, speed: 1.5, radius: 10, height: 0.2, start: [0, 0], size: 1.2}
camera: {width: 320, height: 240, hfov_deg: 80, rate_hz: 15, latency_s: 0.1, noise_std: 0,
         mount_rpy_deg: [0, 5, 0], mount_xyz_m: [0.1, 0, -0.05]}
