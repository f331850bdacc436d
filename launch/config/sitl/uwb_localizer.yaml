# SITL overrides of src/uwb_localizer/config/uwb_localizer.yaml (only values that differ).
frame_id: uwb
# plane_side stays `above` (the default) for the vehicle: it starts 3-8 m up, over anchors
# at 0-3 m, and a coplanar layout (one random scenario in four) has no other way to its
# first fix (no height in SITL: this copy has no rangefinder remap). The pad instance in
# sitl.launch fuses the platform's height and breaks ties with its last fix.
