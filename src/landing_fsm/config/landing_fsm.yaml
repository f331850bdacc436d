# landing_fsm parameters (private, ~). Units: metres, seconds, m/s, radians.
# Defaults shown; every value is validated at start-up (a bad value is reported
# and `landing_fsm/start` is refused). Entries marked [dyn] are live-tunable with
# dynamic_reconfigure (rosrun rqt_reconfigure rqt_reconfigure).

# --- ROS layer ---------------------------------------------------------------
rate_hz: 30.0                  # Hz, setpoint stream / state machine rate, 20..200 (mavros needs >= 20)
auto_start: false              # start the landing once mavros/state says connected, without landing_fsm/start
control_on_target: true        # also run a control update (and publish cmd_vel) on every tag_servo/target
frame_id: map                  # frame_id of mavros/setpoint_velocity/cmd_vel (ENU local frame)
# pad_static_position: [0.0, 0.0, 0.0]  # m, uwb frame; when set, pad/uwb/pose is not used
controller: pid                # tracking law: pid (paper eq. 20-22) | visp_pbvs (ViSP vpServo PBVS)

# --- Autopilot handshake -----------------------------------------------------
arm_on_start: false            # request arming (mavros/cmd/arming) after start
offboard_mode: OFFBOARD        # custom_mode sent to mavros/set_mode (ArduPilot: GUIDED)
stream_before_request_s: 1.0   # s of setpoint streaming before the first OFFBOARD request
request_retry_s: 1.0           # s between repeated set_mode / arming requests
handshake_timeout_s: 10.0      # s from start to OFFBOARD (and armed), else HOLD

# --- Input staleness -----------------------------------------------------------
target_timeout_s: 0.5          # s, tag_servo/target older than this = tag lost
target_max_age_s: 1.2          # s, detection age (msg.age + msg age) above this = tag lost; includes the
                               #   camera latency and a few missed frames
max_prediction_s: 0.3          # s, longest forward prediction of a target to now
uwb_timeout_s: 1.0             # s, uwb/pose and pad/uwb/pose
stale_grace_s: 2.0             # s, stale UWB (in UWB_GUIDANCE) or local pose/velocity: hover in place this long (resume when fresh), then HOLD
pose_timeout_s: 0.5            # s, mavros/local_position/pose
velocity_timeout_s: 0.5        # s, mavros/local_position/velocity_local
state_timeout_s: 3.0           # s, mavros/state
rangefinder_timeout_s: 0.3     # s, mavros/distance_sensor/rangefinder
use_rangefinder: true          # prefer the rangefinder (when in range) for the height above the pad

# --- UWB guidance ----------------------------------------------------------------
cruise_height: 3.0             # m above the pad [dyn]
uwb_max_speed: 1.5             # m/s horizontal, plus the pad's UWB velocity fed forward [dyn]
uwb_slowdown_radius: 2.0       # m, speed falls linearly to 0 inside this radius [dyn]
uwb_kp_z: 0.8                  # (m/s)/m, height hold gain [dyn]

# --- Tracking: position PID (eq. 21-22), per axis, ENU ----------------------------
kp_xy: 1.2                     # (m/s)/m [dyn]
ki_xy: 0.1                     # (m/s)/(m s) [dyn]
kd_xy: 0.05                    # s, derivative on the measurement [dyn]
integral_limit_xy: 0.3         # m/s, |Ki integral| clamp (anti-windup) [dyn]
output_limit_xy: 2.5           # m/s, per-axis law output limit [dyn]
d_filter_tau_xy: 0.1           # s, derivative low-pass time constant [dyn]
integral_zone_xy: 0.05         # m, integrate only while |e| <= this (integral separation) [dyn]
kp_z: 1.0                      # (m/s)/m [dyn]
ki_z: 0.0                      # (m/s)/(m s) [dyn]
kd_z: 0.0                      # s [dyn]
integral_limit_z: 0.0          # m/s [dyn]
output_limit_z: 1.0            # m/s [dyn]
d_filter_tau_z: 0.1            # s [dyn]
integral_zone_z: 0.3           # m [dyn]
feedforward_gain: 1.0          # fraction of the pad velocity (vehicle + relative) fed forward [dyn]
accel_feedforward_s: 0.3       # s, lead: the pad's acceleration (2 s fit of its velocity) x this is fed
                               #   forward too, for pads on curves (0 = off) [dyn]
pbvs_gain_zero: 2.0            # 1/s, visp_pbvs vpAdaptiveGain at zero error [dyn]
pbvs_gain_inf: 0.8             # 1/s, visp_pbvs gain for large errors [dyn]
pbvs_gain_slope: 8.0           # visp_pbvs gain slope at zero error [dyn]

# --- Tracking -> descent -----------------------------------------------------------
hover_height: 2.0              # m, h of eq. 20 [dyn]
track_tolerance: 0.15          # m, |e_xy| to start descending [dyn]
track_height_tolerance: 0.3    # m, |height - h| to start descending [dyn]
track_dwell_s: 1.0             # s inside both tolerances before DESCENDING [dyn]
descent_rate_min: 0.2          # m/s; rate = min(min + per_m * height, max) [dyn]
descent_rate_per_m: 0.25       # 1/s [dyn]
descent_rate_max: 0.6          # m/s [dyn]
descent_tolerance_min: 0.05    # m; tolerance = min(min + per_m * height, track_tolerance) [dyn]
descent_tolerance_per_m: 0.05  # m/m [dyn]
descent_exit_factor: 1.5       # back to TRACKING when |e_xy| > factor * tolerance ... [dyn]
descent_exit_s: 0.3            # s ... for this long (a jump of the estimate is not a drift) [dyn]

# --- Touchdown -------------------------------------------------------------------
touch_height: 0.4              # m, h_touch: TOUCHDOWN below it (or when the tag is lost below it) [dyn]
touchdown_rate: 0.3            # m/s descent in TOUCHDOWN [dyn]
disarm_height: 0.12            # m, disarm at/below this height (or when landed) ...; set just above the
                               #   height read standing on the pad (rangefinder offset, gear; sim: 0.1) [dyn]
disarm_max_error: 0.12         # m ... if |e_xy| <= this ... [dyn]
disarm_max_rel_speed: 0.3      # m/s ... and the relative horizontal speed <= this [dyn]
touchdown_max_error: 0.2       # m, larger (dead-reckoned) error in TOUCHDOWN -> retry [dyn]
touchdown_timeout_s: 4.0       # s in TOUCHDOWN without a safe disarm -> retry
landed_speed: 0.05             # m/s, |vz| below this in TOUCHDOWN counts as standing on the pad
landed_time_s: 0.3             # s of standing still to count as landed
disarm_timeout_s: 3.0          # s after the first disarm request without disarm -> HOLD
max_retries: 3                 # fallbacks to UWB_GUIDANCE before HOLD [dyn]

# --- HOLD ------------------------------------------------------------------------
hold_climb_rate: 0.0           # m/s climb on entering HOLD (0 = hold height) [dyn]
hold_climb_s: 2.0              # s the climb lasts

# --- Command limits (every state and law) ------------------------------------------
max_horizontal_speed: 2.5      # m/s, norm of the horizontal setpoint [dyn]
max_up_speed: 1.0              # m/s [dyn]
max_down_speed: 1.0            # m/s [dyn]
max_accel: 3.0                 # m/s^2, slew limit of the setpoint vector [dyn]
