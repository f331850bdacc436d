# landing_fsm parameters (private, ~). Units: metres, seconds, m/s, radians.
# Defaults shown. Every numeric value has a physical range, quoted as [min, max] unit
# after the '#' (the bounds and their physics: src/core/params.cpp); it is enforced in
# one place, landing_fsm::validate(), at start-up and at every dynamic_reconfigure
# request. At start-up a bad value is reported naming the key, its value, range and
# unit, zero setpoints keep streaming and `landing_fsm/start` is refused; a bad
# reconfigure is rejected the same way and the values in force are kept. Entries
# marked [dyn] are live-tunable with dynamic_reconfigure (rosrun rqt_reconfigure
# rqt_reconfigure), subject to reconfigure_lock. tau = 0.37 s is the paper's
# vision-loop latency: a P loop around it is unstable above pi/(2 tau) = 4.25 1/s.

# --- ROS layer ---------------------------------------------------------------
rate_hz: 30.0                  # [20, 200] Hz, setpoint stream / state machine rate (mavros/PX4: >= 20 Hz stream)
auto_start: false              # start the landing once mavros/state says connected, without landing_fsm/start
control_on_target: true        # also run a control update (and publish cmd_vel) on every tag_servo/target
frame_id: map                  # frame_id of mavros/setpoint_velocity/cmd_vel (ENU local frame)
# pad_static_position: [0.0, 0.0, 0.0]  # m, uwb frame; when set, pad/uwb/pose is not used
controller: pid                # tracking law: pid (paper eq. 20-22) | visp_pbvs (ViSP vpServo PBVS)
reconfigure_lock: descent      # none | descent | flight: dynamic_reconfigure changes are refused (ERROR, values
                               #   kept) in DESCENDING/TOUCHDOWN (descent) or in every active state and HOLD
                               #   (flight); not itself reconfigurable. Another value refuses to start.

# --- Autopilot handshake -----------------------------------------------------
arm_on_start: false            # request arming (mavros/cmd/arming) after start
offboard_mode: OFFBOARD        # custom_mode sent to mavros/set_mode (ArduPilot: GUIDED)
stream_before_request_s: 1.0   # [0, 10] s of setpoint streaming before the first OFFBOARD request
request_retry_s: 1.0           # [0.1, 10] s between repeated set_mode / arming requests (> 10 Hz floods mavros)
handshake_timeout_s: 10.0      # [1, 120] s from start to OFFBOARD (and armed), else HOLD

# --- Input staleness -----------------------------------------------------------
target_timeout_s: 0.5          # [0.05, 5] s, tag_servo/target older than this = tag lost
target_max_age_s: 1.2          # [0.1, 5] s, detection age (msg.age + msg age) above this = tag lost; includes
                               #   the camera latency and a few missed frames
max_prediction_s: 0.3          # [0, 2] s, longest forward prediction of a target to now
vision_uwb_gate: 2.0           # [0, 20] m, a visible target further than this from where the UWB
                               #   fixes put the pad (pad fix minus vehicle fix, both carried to now)
                               #   is not used (a spoofed target, another tag); 0 = off. The two
                               #   fixes' horizontal errors (~0.2 m each at 0.1 m range noise) and
                               #   their carried-forward age (<= uwb_timeout_s x velocity error)
                               #   stay well below 1 m; a pad misplaced by 2 m is a different one
uwb_timeout_s: 1.0             # [0.05, 10] s, uwb/pose and pad/uwb/pose
stale_grace_s: 2.0             # [0, 10] s, stale UWB (in UWB_GUIDANCE) or local pose/velocity: hover in place
                               #   this long (resume when fresh), then HOLD
pose_timeout_s: 0.5            # [0.02, 5] s, mavros/local_position/pose
velocity_timeout_s: 0.5        # [0.02, 5] s, mavros/local_position/velocity_local
state_timeout_s: 3.0           # [1.5, 30] s, mavros/state (1 Hz heartbeat: one late one must not be a failsafe)
rangefinder_timeout_s: 0.3     # [0.02, 5] s, mavros/distance_sensor/rangefinder
use_rangefinder: true          # prefer the rangefinder (when in range) for the height above the pad

# --- UWB guidance ----------------------------------------------------------------
cruise_height: 3.0             # [0.5, 20] m above the pad (above 20 m a 0.38 m tag is < 8 px) [dyn]
uwb_max_speed: 1.5             # [0.05, 15] m/s horizontal, plus the pad's UWB velocity fed forward [dyn]
uwb_slowdown_radius: 2.0       # [0.1, 50] m, speed falls linearly to 0 inside this radius [dyn]
uwb_kp_z: 0.8                  # [0, 4.2] (m/s)/m, height hold gain (P loop: < pi/(2 tau)) [dyn]

# --- Tracking: position PID (eq. 21-22), per axis, ENU ----------------------------
kp_xy: 1.2                     # [0, 4.2] (m/s)/m, unstable above pi/(2 tau) with tau = 0.37 s [dyn]
ki_xy: 0.1                     # [0, 1.5] (m/s)/(m s), PI zero 3x below the crossover at kp = pi/(4 tau) [dyn]
kd_xy: 0.05                    # [0, 0.5] s, derivative on the measurement (velocity feedback, margin 2) [dyn]
integral_limit_xy: 0.3         # [0, 5] m/s, |Ki integral| clamp (anti-windup), <= output_limit_xy [dyn]
output_limit_xy: 2.5           # [0.05, 15] m/s, per-axis law output limit [dyn]
d_filter_tau_xy: 0.1           # [0, 1] s, derivative low-pass time constant [dyn]
integral_zone_xy: 0.05         # [0.001, 20] m, integrate only while |e| <= this (integral separation) [dyn]
kp_z: 1.0                      # [0, 4.2] (m/s)/m [dyn]
ki_z: 0.0                      # [0, 1.5] (m/s)/(m s) [dyn]
kd_z: 0.0                      # [0, 0.5] s [dyn]
integral_limit_z: 0.0          # [0, 5] m/s, <= output_limit_z [dyn]
output_limit_z: 1.0            # [0.05, 5] m/s [dyn]
d_filter_tau_z: 0.1            # [0, 1] s [dyn]
integral_zone_z: 0.3           # [0.001, 20] m [dyn]
feedforward_gain: 1.0          # [0, 1.5], fraction of the pad velocity (vehicle + relative) fed forward [dyn]
accel_feedforward_s: 0.3       # [0, 2] s, lead: the pad's acceleration (2 s fit of its velocity) x this is fed
                               #   forward too, for pads on curves (0 = off) [dyn]
pbvs_gain_zero: 2.0            # [0.01, 4.2] 1/s, visp_pbvs vpAdaptiveGain at zero error (a P loop) [dyn]
pbvs_gain_inf: 0.8             # [0.01, 4.2] 1/s, visp_pbvs gain for large errors [dyn]
pbvs_gain_slope: 8.0           # [0.01, 100] 1/(s m), visp_pbvs gain slope at zero error [dyn]

# --- Tracking -> descent -----------------------------------------------------------
hover_height: 2.0              # [0.5, 20] m, h of eq. 20 [dyn]
track_tolerance: 0.15          # [0.01, 2] m, |e_xy| to start descending [dyn]
track_height_tolerance: 0.3    # [0.01, 5] m, |height - h| to start descending [dyn]
track_dwell_s: 1.0             # [0, 10] s inside both tolerances before DESCENDING [dyn]
descent_rate_min: 0.2          # [0.01, 3] m/s; rate = min(min + per_m * height, max) [dyn]
descent_rate_per_m: 0.25       # [0, 3] 1/s [dyn]
descent_rate_max: 0.6          # [0.01, 3] m/s (vortex ring state above ~2-3 m/s of vertical descent) [dyn]
descent_tolerance_min: 0.05    # [0.005, 1] m; tolerance = min(min + per_m * height, track_tolerance) [dyn]
descent_tolerance_per_m: 0.05  # [0, 1] m/m [dyn]
descent_exit_factor: 1.5       # [1, 5], back to TRACKING when |e_xy| > factor * tolerance ... [dyn]
descent_exit_s: 0.3            # [0, 5] s ... for this long (a jump of the estimate is not a drift) [dyn]

# --- Touchdown -------------------------------------------------------------------
touch_height: 0.4              # [0.05, 2] m, h_touch: TOUCHDOWN below it (or when the tag is lost below it) [dyn]
touchdown_rate: 0.3            # [0.05, 1.5] m/s descent in TOUCHDOWN (1.5 m/s = an 11 cm free drop) [dyn]
disarm_height: 0.12            # [0, 1] m, disarm at/below this height (or when landed) ...; set just above the
                               #   height read standing on the pad (rangefinder offset, gear; sim: 0.1) [dyn]
disarm_max_error: 0.12         # [0.005, 1] m ... if |e_xy| <= this ... [dyn]
disarm_max_rel_speed: 0.3      # [0.01, 2] m/s ... and the relative horizontal speed <= this [dyn]
touchdown_max_error: 0.2       # [0.01, 2] m, larger (dead-reckoned) error in TOUCHDOWN -> retry [dyn]
touchdown_timeout_s: 4.0       # [0.5, 60] s in TOUCHDOWN without a safe disarm -> retry
landed_speed: 0.05             # [0.005, 0.5] m/s, |vz| below this in TOUCHDOWN counts as standing on the pad
landed_time_s: 0.3             # [0.05, 5] s of standing still to count as landed
disarm_timeout_s: 3.0          # [0.5, 30] s after the first disarm request without disarm -> HOLD
max_retries: 3                 # [0, 10] fallbacks to UWB_GUIDANCE before HOLD (an integer) [dyn]

# --- HOLD ------------------------------------------------------------------------
hold_climb_rate: 0.0           # [0, 5] m/s climb on entering HOLD (0 = hold height), <= max_up_speed [dyn]
hold_climb_s: 2.0              # [0, 30] s the climb lasts

# --- Command limits (every state and law; a lowered limit acts at once) -------------
max_horizontal_speed: 2.5      # [0.05, 15] m/s, norm of the horizontal setpoint (multirotors: ~15 m/s) [dyn]
max_up_speed: 1.0              # [0.05, 5] m/s (PX4 MPC_Z_VEL_MAX_UP default 3) [dyn]
max_down_speed: 1.0            # [0.05, 3] m/s (vortex ring state above ~2-3 m/s; PX4 MPC_Z_VEL_MAX_DN 1.5) [dyn]
max_accel: 3.0                 # [0.1, 9.8] m/s^2, slew limit of the setpoint vector (<= 1 g = 45 deg tilt) [dyn]
