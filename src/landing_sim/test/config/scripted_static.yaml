# rostest scenario: a static pad at the origin, the vehicle 1.3 m away at 2 m,
# no estimator drift so that the scripted flight knows where it is going.
seed: 3
duration_s: 40
vehicle: {start: [1.0, -0.8, 2.0], max_speed: 2.0, tau_s: 0.3, max_accel: 3.0}
platform: {motion: static, start: [0.0, 0.0], size: 1.0}
tag: {family: tag36h11, id: 0, size: 0.38}
camera: {width: 320, height: 240, hfov_deg: 94, rate_hz: 8, latency_s: 0.37, noise_std: 2.0}
autopilot: {drift_std: 0.0, velocity_noise_std: 0.0}
