# SITL overrides of src/tag_servo/config/tag_servo.yaml (only values that differ).
target_rate: 50.0
accel_noise: 0.5
