# The vehicle's overrides of src/pad_estimator/config/pad_estimator.yaml (documented there):
# none. A pad that turns, sways or brakes wants the SITL filter (config/sitl/pad_estimator.yaml).
{}
