# SITL overrides of src/tag_servo/config/tag_servo.yaml (only values that differ):
# none; the filter's moved to pad_estimator.yaml beside this file.
{}
