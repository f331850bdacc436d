# The vehicle's overrides of src/landing_fsm/config/landing_fsm.yaml (documented there).
# PX4 takes OFFBOARD; ArduPilot: offboard_mode: GUIDED. Arming stays with the pilot.
offboard_mode: OFFBOARD
arm_on_start: false
cruise_height: 3.0
hover_height: 2.0
