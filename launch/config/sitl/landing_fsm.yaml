# SITL overrides of src/landing_fsm/config/landing_fsm.yaml (only values that differ).
rate_hz: 30.0
# tag_servo's constant-velocity filter lags a pad on a curve by ~0.85 s of its
# velocity (fast.yaml: 1.5 m/s on a 10 m circle gave a steady 0.16 m offset towards
# the centre); the lead covers that lag plus the autopilot's 0.3 s velocity loop.
accel_feedforward_s: 1.1
# The 0.38 m tag leaves the view below ~0.25 m, so the last metres of TOUCHDOWN are
# dead-reckoned; a faster final descent shortens that extrapolation.
touchdown_rate: 0.5
# Below ~0.25 m the pad's position is extrapolated with the filter's relative
# velocity for up to ~0.6 s; on fast.yaml that estimate drifted to 0.12-0.13 m while
# the true error was 3-4 cm, refusing the disarm on the pad. 0.2 m from the centre of
# the 1 m pad is still well on it (= touchdown_max_error, the retry threshold).
disarm_max_error: 0.2
