# The vehicle's overrides of src/uwb_localizer/config/uwb_localizer.yaml (documented there).
# Surveyed anchor antenna positions, metres, frame `uwb` (ENU-aligned: x east, y north,
# z up; its yaw must match the autopilot's `map` frame). IDs as the UWB driver reports them.
anchors:
  A0: [-10.0, -10.0, 0.2]
  A1: [10.0, -10.0, 2.5]
  A2: [10.0, 10.0, 0.2]
  A3: [-10.0, 10.0, 2.5]
  A4: [0.0, -12.0, 1.5]
  A5: [0.0, 12.0, 1.0]
default_range_std: 0.10   # m, your driver's ranging noise if it does not report range_std
# These anchors (0.2-2.5 m) straddle the landing volume: no half-space holds, a tie of the
# two mirror sides goes to the last fix. Anchors at floor level: `above`.
plane_side: either
