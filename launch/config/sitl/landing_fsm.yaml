# SITL overrides of src/landing_fsm/config/landing_fsm.yaml (only values that differ).
rate_hz: 30.0
# The lead covers the autopilot's velocity loop (tau 0.3 s) and tilt lag (0.05 s);
# tag_servo's pad-acceleration state (sitl/tag_servo.yaml) removes the filter's own lag
# on a curve, which needed 1.1 s with the constant-velocity model.
accel_feedforward_s: 0.35
# The 0.38 m tag leaves the view below ~0.25 m, so the last metres of TOUCHDOWN are
# dead-reckoned; a faster final descent shortens that extrapolation.
touchdown_rate: 0.5
# Below ~0.25 m the pad's position is extrapolated with the filter's relative
# velocity for up to ~0.6 s; on fast.yaml that estimate drifted to 0.12-0.13 m while
# the true error was 3-4 cm, refusing the disarm on the pad. 0.2 m from the centre of
# the 1 m pad is still well on it (= touchdown_max_error, the retry threshold).
disarm_max_error: 0.2
