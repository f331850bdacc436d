# Overrides for the rostests: a small, quick landing (about 10 s) against the fake
# autopilot of test_nodelet.cpp. Everything else comes from config/landing_fsm.yaml.
arm_on_start: true
stream_before_request_s: 0.5
cruise_height: 2.5
hover_height: 1.5
track_dwell_s: 0.5
descent_rate_max: 0.5
touchdown_timeout_s: 3.0
