# SITL overrides of src/tag_servo/config/tag_servo.yaml (only values that differ).
target_rate: 50.0
# A pad that turns (fast.yaml: 1.5 m/s on a 10 m circle): estimate its acceleration, so
# that the 0.37 s old detections are predicted along the curve (the constant-velocity
# model missed ~3 cm). The simulator's detections are millimetre-accurate, which is why
# the velocity noise can be this low.
pad_accel_std: 0.2
pad_accel_tau: 5.0
accel_noise: 0.05
