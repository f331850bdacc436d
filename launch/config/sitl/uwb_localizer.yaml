# SITL overrides of src/uwb_localizer/config/uwb_localizer.yaml (only values that differ).
frame_id: uwb
