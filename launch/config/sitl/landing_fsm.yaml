# SITL overrides of src/landing_fsm/config/landing_fsm.yaml (only values that differ).
rate_hz: 30.0
