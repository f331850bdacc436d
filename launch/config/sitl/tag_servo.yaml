# SITL overrides of src/tag_servo/config/tag_servo.yaml (only values that differ).
target_rate: 50.0
