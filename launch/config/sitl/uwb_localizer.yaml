# SITL overrides of src/uwb_localizer/config/uwb_localizer.yaml (only values that differ).
frame_id: uwb
# The scenarios' anchors (the paper's: 0.2-2.5 m) straddle the landing volume - the vehicle
# lands below their mean plane - so no half-space holds: a tie of the two mirror sides goes
# to the last fix (src/uwb_localizer/README.md, "The side of the plane").
plane_side: either
