# pad_estimator (PadEstimatorNodelet): the one estimate of the landing pad relative to the
# vehicle. Every parameter with its unit and default; a bad value refuses the start-up,
# naming its key. Inputs: tag_servo/pad_measurement (tag poses, level frame),
# mavros/local_position/velocity_local (the vehicle's velocity, ENU), uwb/pose and
# pad/uwb/pose (uwb_localizer's fixes), mavros/distance_sensor/rangefinder and
# mavros/imu/data (the beam's tilt). Outputs:
# pad_estimator/target (landing_msgs/LandingTarget, predicted to each tick) and
# pad_estimator/innovations (landing_msgs/EstimatorInnovation, one per measurement).

# --- Kalman filter (paper eq. 11-19) -------------------------------------------------
accel_noise: 0.1          # m/s^2/sqrt(Hz), white-acceleration density of the pad's relative motion
pad_accel_std: 0.0        # m/s^2, std of the pad's own acceleration (Singer model); 0 = the
                          # paper's constant-velocity model. Set it for pads that turn or brake:
                          # predicting a 0.37 s old detection with constant velocity misses
                          # 1/2 a L^2 (3 cm at 1.5 m/s on a 10 m circle)
pad_accel_tau: 2.0        # s, correlation time of the pad's acceleration
pad_yaw_rate_std: 0.0     # rad/s in [0, 10], std of the pad's yaw rate; 0 = its heading is not estimated.
                          # > 0: the heading (measured from the tag) and its rate are states, and the
                          # pad's velocity turns with it (a pad on a vehicle: constant velocity in its
                          # own frame), so a turn's acceleration, yaw_rate x v, is known as soon as
                          # the turn is, where the Singer state trails it round a circle
pad_yaw_rate_tau: 5.0     # s, correlation time of the pad's yaw rate (how long a turn is held)
maneuver_switch: 0.0      # s in [0, 1e6], mean time a pad keeps to steady or manoeuvring motion; 0 = one
                          # model. > 0 (needs pad_accel_std > 0): an IMM runs a steady model (no
                          # acceleration but the turn) beside the Singer one and mixes them by how
                          # well each predicts the detections, so a pad that drives straight or
                          # stands is not extrapolated with the Singer state's wander while blind
steady_accel_noise: 0.01  # m/s^2/sqrt(Hz) in (0, accel_noise], the white acceleration of the steady model
                          # (with maneuver_switch > 0) and of the sway models: quieter than accel_noise, or
                          # the steady model follows a mild sway as well as the manoeuvring model does
                          # and the sway's acceleration is diluted by the mixture (narrow_camera_sway:
                          # descent RMS 3.8 -> 5.9 cm with it equal to accel_noise), and the sway models,
                          # looser than the steady one, lose to it at each zero crossing of the sway's
                          # acceleration (the estimate then drops to zero for half a second)
sway_models: 0            # int in [0, 16], sway models in the IMM (needs maneuver_switch > 0); 0 = none.
                          # Each makes the pad's acceleration a lightly damped oscillator of one
                          # period, so a sway is predicted over the latency without the Singer
                          # state's lag; the periods are spaced geometrically over
                          # [sway_period_min, sway_period_max] and the IMM weighs them
sway_period_min: 4.0      # s in [0.1, 1000], shortest sway period of the bank
sway_period_max: 20.0     # s in [sway_period_min, 1000], longest (one model: sway_period_min)
sway_accel_std: 0.5       # m/s^2 in [0.001, 100], std of a sway's acceleration (0.8 m every 8 s: 0.35)
sway_damping: 0.05        # in (0, 1), the oscillator's damping ratio: a sway's amplitude and phase
                          # may change over 1 / (damping w), 3.2 periods at 0.05. Stiff models
                          # (low std and damping) let the IMM tell the periods apart; then space
                          # them finely (SITL: 9 over 4-20 s, within 11 % of any period)
initial_velocity_std: 1.0 # m/s, relative velocity uncertainty when the filter (re)starts
vehicle_velocity_std: 0.02 # m/s in [0, 10], noise of each vehicle velocity sample (mavros velocity_local;
                          # SITL's 0.02): the displacement integrated from them carries it into the
                          # predicted relative position, which is otherwise too sure at low heights; 0 = exact
gate_chi2: 16.27          # Mahalanobis gate on the 3-D innovation (chi-square, 3 dof, 99.9 %)
max_rejections: 4         # consecutive gated detections, consistent with one another, that restart the filter on them
history: 1.5              # s, detections captured longer ago than the newest minus this are stale
reset_timeout: 2.0        # s without a fused detection: the next one starts a new estimate (the old
                          # velocity says nothing any more)
confirm_window: 0.5       # s in [0, history]: a new estimate is published once a second detection
                          # fits the first within this; else it starts over on the newer one
                          # (0 = off: the first detection is published at once). Why:
                          # one tag16h5 false detection otherwise became a target (landing_fsm
                          # acquired it, UWB refused it, a retry was spent); 0.5 s = two frames at
                          # 5 Hz with one missed; relative speeds up to sqrt(gate_chi2) x
                          # initial_velocity_std (4 m/s) confirm. The first tag pose on an estimate
                          # that only UWB holds (none fused within reset_timeout) waits for a second
                          # one the same way (innovations: unconfirmed), then both are fused

# --- UWB relative fixes (the pad's fix minus the vehicle's) --------------------------------
uwb_bias_std: 0.5         # m in [0, 100], steady-state std of the relative fix's bias per axis (a state:
                          # the anchors' geometry and multipath make it decimetres that drift over tens
                          # of seconds). The tag poses measure it; a tag pose further than ~4 of it from
                          # where UWB puts the pad is gated, and while UWB keeps vouching for the
                          # estimate such poses never restart it (a spoof, a wrong tag: the 2 m the
                          # landing_fsm gate used to allow). 0 = the fixes are unbiased
uwb_bias_tau: 30.0        # s, over which the bias's variance grows by 2 uwb_bias_std^2 (a random walk)
uwb_gate_chi2: 16.27      # Mahalanobis gate on the fix's 3-dof innovation (99.9 %)
uwb_tag_holdoff: 3.0      # s in [0, 60]: fixes this soon after a fused tag pose correct only their bias
                          # (innovations topic: held_off), not the pad. Blind after the tag (the final descent below the
                          # board's fit height), the prediction from millimetre poses beats decimetre fixes
                          # near the ground, which the models' conservative spread let pull it:
                          # narrow_camera_sway 10 trials 3.62 / 10.04 cm mean / max with them fused
                          # (docs/results.md, 2026-12-24). 0 = always fused
uwb_pair_max_gap: 0.3     # s in [0.001, 2]: a vehicle fix is paired with the newest pad fix this close
pad_static_position: []   # [x, y, z] m in the uwb frame: the pad stands there (no pad UWB tag); [] = it
                          # carries one (pad/uwb/pose)
uwb_frame: uwb            # frame_id of uwb/pose and pad/uwb/pose (ENU axes, as map's)

# --- rangefinder (height over the pad) ---------------------------------------------------
use_rangefinder: true     # fuse mavros/distance_sensor/rangefinder (its beam along the body's -z,
                          # tilted with the IMU attitude)
rangefinder_std: 0.02     # m in [0.0001, 10], 1-sigma of one range
height_gate_chi2: 10.83   # gate on a range's 1-dof innovation (99.9 %). A range is the pad's height
                          # only where the point its beam met (tilt included) is inside the pad's top
                          # (PadMeasurement.surface_radius, from tag_servo's board) with the estimate's
                          # horizontal uncertainty to spare; elsewhere (off_pad) the surface under it
                          # is only reported (LandingTarget.surface_drop)
height_timeout: 0.3       # s, LandingTarget.surface_drop is NaN when the newest range is older

# --- output --------------------------------------------------------------------------
visibility_timeout: 1.0   # s, LandingTarget.visible while the last fused tag capture is younger
prediction_timeout: 10.0  # s in [reset_timeout, 60]: how long after the last fused tag capture the
                          # estimate is still predicted and published (a blind final descent:
                          # landing_fsm's touchdown_timeout_s, 4 s, plus the descent and its
                          # pauses), then dropped (position_valid false)
target_rate: 50.0         # Hz in [30, 1000], pad_estimator/target timer rate (predicted to each tick)
level_axes_frame: map     # LandingTarget header.frame_id: the axes of the level frame (ENU)

# --- input timing ----------------------------------------------------------------------
velocity_wait: 0.3        # s (ROS time) in [0, 1]: how long a tag pose waits for the vehicle
                          # velocity sample at or after its capture before it is fused with the
                          # newest one held (the samples travel on their own connection)
input_max_gap: 0.1        # s, the longest velocity interval interpolated across (a dropout)
max_future_stamp: 0.5     # s, in (0, history): velocity and tag stamps further ahead of now are
                          # refused (clock jumps); twice the clock lag of a loaded replay (0.26 s)
