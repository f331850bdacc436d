# The landing pad relative to the vehicle: pad_estimator's one filter (tag poses, UWB fixes,
# the rangefinder, the vehicle's velocity), predicted to header.stamp. The only estimate
# landing_fsm uses.
#
# Level frame: origin at the vehicle (base_link), axes of header.frame_id (the autopilot's
# map, ENU: x east, y north, z up). Gravity-aligned and not rotating with the vehicle, so
# nothing in it depends on when the heading was read.
std_msgs/Header header            # stamp = time the state is valid for (pad_estimator's tick)

uint8 SOURCE_NONE = 0
uint8 SOURCE_TAG = 1              # a pose of the pad's tags (tag_servo/pad_measurement)
uint8 SOURCE_UWB = 2              # the pad's UWB fix minus the vehicle's (uwb_localizer)
uint8 SOURCE_RANGEFINDER = 3      # the rangefinder's height over the pad
uint8 source                      # the source that last corrected the state

bool position_valid               # an estimate exists (position, velocity below are set)
bool visible                      # a tag pose was fused within ~visibility_timeout
float64 age                       # s from the capture of the last fused tag pose to the stamp (inf: none)
float64 uwb_age                   # s from the last fused UWB relative fix to the stamp (inf: none)
geometry_msgs/Point position      # m, pad centre minus vehicle (z < 0: pad below)
geometry_msgs/Vector3 velocity    # m/s, the pad's velocity relative to the vehicle
geometry_msgs/Vector3 pad_velocity  # m/s, the pad's own velocity: `velocity` plus the vehicle
                                  # velocity sample the filter used at the stamp (the relative
                                  # velocity carries that sample's noise; only the same sample
                                  # takes it out again, docs/results.md 2026-12-18)
bool acceleration_valid           # the filter estimates the pad's acceleration (else 0 below)
geometry_msgs/Vector3 acceleration  # m/s^2, the pad's own: the Singer / sway state plus the
                                  # turn, pad_yaw_rate x pad_velocity
bool heading_valid                # the filter estimates the pad's heading and has measured it
float64 pad_yaw                   # rad, the pad's x axis from the frame's x, counter-clockwise
float64 pad_yaw_rate              # rad/s, counter-clockwise
bool height_valid                 # height below is estimated
float64 height                    # m, the vehicle above the pad centre (-position.z)
float64 height_std                # m, 1-sigma
float64 surface_drop              # m, how much farther the surface under the rangefinder is than the
                                  # pad: its newest range's innovation, fused or gated (the ground
                                  # beside a raised pad); NaN without a recent range
float64 clearance                 # m, the vehicle above the surface under the rangefinder (its newest
                                  # range, tilt-corrected), whatever that surface is: the pad or the
                                  # ground beside it; NaN without a range within height_timeout
float64[81] covariance            # of (x y z vx vy vz ax ay az), row-major, m, m/s, m/s^2
float64 maneuver_probability      # the IMM's weight on the manoeuvring models (1 with one model)
float64 sway_probability          # ... on the sway models together
float64 sway_period               # s, the likeliest sway model's period (0 without)
