seed: 18446744073709551615
duration_s: 1
vehicle: {start: [0, 0, 5], yaw_deg: 90, max_speed: 1, tau_s: 0.2, max_accel: 2,
          attitude_tau_s: 0.04, gear_height: 0.1, drag: 0.2, wind_reject_tau_s: 1,
          max_touchdown_speed: 1}
platform: {motion: sine, speed: 0.5, heading_deg: 45, amplitude: 1, period_s: 4, height: 0,
           start: [1, 2], size: 1}
uwb: {anchors: [[0, 0, 0], [5, 0, 1], [0, 5, 2], [5, 5, 0]], rate_hz: 200, range_std: 0,
      nlos_prob: 1, nlos_bias: 0.5, dropout_prob: 0.5}
wind: {mean: [1, -1], gust_std: 0.5, gust_tau_s: 2}
autopilot: {start_mode: AUTO.LOITER, offboard_stream_s: 0, setpoint_timeout_s: 0.5,
            hold_gain: 1, land_speed: 0.5, drift_std: 0, drift_tau_s: 30,
            velocity_noise_std: 0, rangefinder_std: 0, rangefinder_min: 0,
            rangefinder_max: 8}
faults:
  - {kind: uwb_anchor_dropout, at_s: 0, duration_s: 1, anchors: [A0, A3]}
  - {kind: nlos_burst, at_s: 0.5, duration_s: 0.1, bias: 2}
  - {kind: latency_spike, at_s: 0, duration_s: 1, extra_latency_s: 0.5}
