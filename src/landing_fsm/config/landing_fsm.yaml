# landing_fsm parameters (private, ~). Units: metres, seconds, m/s, radians.
# Defaults shown. Every numeric value has a physical range, quoted as [min, max] unit
# after the '#', with the reason on its "why:" line (the same table as
# src/core/params.cpp, which the messages quote); it is enforced in
# one place, landing_fsm::validate(), at start-up and at every dynamic_reconfigure
# request. At start-up a bad value is reported naming the key, its value, range and
# unit, zero setpoints keep streaming and `landing_fsm/start` is refused; a bad
# reconfigure is rejected the same way and the values in force are kept. Entries
# marked [dyn] are live-tunable with dynamic_reconfigure (rosrun rqt_reconfigure
# rqt_reconfigure), subject to reconfigure_lock. tau = 0.37 s is the paper's
# vision-loop latency: a P loop around it is unstable above pi/(2 tau) = 4.25 1/s.

# --- ROS layer ---------------------------------------------------------------
rate_hz: 30.0                  # [20, 200] Hz, setpoint stream / state machine rate
                               #   why: the stack streams setpoints at >= 20 Hz (PX4 leaves OFFBOARD after 0.5 s without one); above 200 Hz no input is newer
auto_start: false              # start the landing once mavros/state says connected, without landing_fsm/start
control_on_target: true        # also run a control update (and publish cmd_vel) on every pad_estimator/target
frame_id: map                  # frame_id of mavros/setpoint_velocity/cmd_vel (ENU local frame)
controller: pid                # tracking law: pid (paper eq. 20-22) | visp_pbvs (ViSP vpServo PBVS)
reconfigure_lock: descent      # none | descent | flight: dynamic_reconfigure changes are refused (ERROR, values
                               #   kept) in DESCENDING/TOUCHDOWN (descent) or in every active state and HOLD
                               #   (flight); not itself reconfigurable. Another value refuses to start.

# --- Autopilot handshake -----------------------------------------------------
arm_on_start: false            # request arming (mavros/cmd/arming) after start
offboard_mode: OFFBOARD        # custom_mode sent to mavros/set_mode (ArduPilot: GUIDED)
stream_before_request_s: 1.0   # [0, 10] s of setpoint streaming before the first OFFBOARD request
                               #   why: PX4 accepts OFFBOARD only with a live stream (~1 s is plenty); longer is a typo
request_retry_s: 1.0           # [0.1, 10] s between repeated set_mode / arming requests
                               #   why: faster than 10 Hz floods mavros' command link; slower than 10 s never converges
handshake_timeout_s: 10.0      # [1, 120] s from start to OFFBOARD (and armed), else HOLD
                               #   why: a mode switch takes < 1 s; 2 min is a stale start

# --- Input staleness -----------------------------------------------------------
target_timeout_s: 0.5          # [0.05, 5] s, pad_estimator/target older than this = no estimate (tag lost)
                               #   why: below a 20 Hz camera period every gap is a loss; a 5 s old pad is metres away
target_max_age_s: 1.2          # [0.1, 5] s, detection age (msg.age + msg age) above this = tag lost; includes
                               #   the camera latency and a few missed frames
                               #   why: must exceed the camera latency (0.37 s in the paper); 5 s old detections are useless
uwb_timeout_s: 1.0             # [0.05, 10] s, since pad_estimator's last fused UWB fix (LandingTarget.uwb_age)
                               #   why: UWB fixes come at ~10 Hz
stale_grace_s: 2.0             # [0, 10] s, stale UWB (in UWB_GUIDANCE) or local pose/velocity: hover in place
                               #   this long (resume when fresh), then HOLD
                               #   why: hovering on the autopilot's own estimate drifts; 10 s is the most worth waiting
pose_timeout_s: 0.5            # [0.02, 5] s, mavros/local_position/pose
                               #   why: mavros local position comes at 30-50 Hz
velocity_timeout_s: 0.5        # [0.02, 5] s, mavros/local_position/velocity_local
                               #   why: mavros local velocity comes at 30-50 Hz
state_timeout_s: 3.0           # [1.5, 30] s, mavros/state
                               #   why: mavros/state follows the 1 Hz heartbeat: below 1.5 s one late heartbeat is a failsafe

# --- UWB guidance ----------------------------------------------------------------
cruise_height: 3.0             # [0.5, 20] m above the pad [dyn]
                               #   why: above 20 m a 0.38 m tag spans < 8 px on a 640 px 80 deg camera, below what AprilTag decodes
uwb_max_speed: 1.5             # [0.05, 15] m/s horizontal, plus the pad's UWB velocity fed forward [dyn]
                               #   why: a multirotor's horizontal speed limit is ~15 m/s
uwb_slowdown_radius: 2.0       # [0.1, 50] m, speed falls linearly to 0 inside this radius [dyn]
                               #   why: UWB anchor fields span tens of metres
uwb_kp_z: 0.8                  # [0, 4.2] (m/s)/m, height hold gain [dyn]
                               #   why: P loop on a delayed height: unstable above pi/(2 tau) = 4.2 with tau = 0.37 s

# --- Tracking: position PID (eq. 21-22), per axis, ENU ----------------------------
kp_xy: 1.2                     # [0, 4.2] (m/s)/m [dyn]
                               #   why: P loop with the 0.37 s vision latency tau is unstable above pi/(2 tau) = 4.2
ki_xy: 0.3                     # [0, 1.5] (m/s)/(m s) [dyn]; trims the steady offset a curve leaves (fast.yaml, observer at 0.3 s: 4.0 -> 2.9 cm descent RMS)
                               #   why: the PI zero ki/kp must stay 3x below the crossover kp: ki <= kp^2/3 = 1.5 at the well-damped kp = pi/(4 tau) = 2.1
kd_xy: 0.05                    # [0, 0.5] s, derivative on the measurement [dyn]
                               #   why: feeds the measured velocity back through the delay: kd < 1 is stable for any vehicle response (small gain), 0.5 keeps a margin of 2
integral_limit_xy: 0.3         # [0, 5] m/s, |Ki integral| clamp (anti-windup), <= output_limit_xy [dyn]
                               #   why: the integral only trims a bias; <= output_limit_xy
output_limit_xy: 2.5           # [0.05, 15] m/s, per-axis law output limit [dyn]
                               #   why: a multirotor's horizontal speed limit is ~15 m/s
d_filter_tau_xy: 0.1           # [0, 1] s, derivative low-pass time constant [dyn]
                               #   why: a low-pass slower than ~3x the latency removes the D term
integral_zone_xy: 0.05         # [0.001, 20] m, integrate only while |e| <= this (integral separation) [dyn]
                               #   why: wider than the camera footprint at the highest hover (~17 m at 20 m) is no zone
kp_z: 1.0                      # [0, 4.2] (m/s)/m [dyn]
                               #   why: P loop on the vision/rangefinder height with up to 0.37 s latency: pi/(2 tau) = 4.2
ki_z: 0.0                      # [0, 1.5] (m/s)/(m s) [dyn]
                               #   why: as ki_xy: ki <= kp^2/3 at kp = pi/(4 tau)
kd_z: 0.0                      # [0, 0.5] s [dyn]
                               #   why: as kd_xy: velocity feedback through the delay, small-gain margin 2
integral_limit_z: 0.0          # [0, 5] m/s, <= output_limit_z [dyn]
                               #   why: the integral only trims a bias; <= output_limit_z
output_limit_z: 1.0            # [0.05, 5] m/s [dyn]
                               #   why: multirotor climb/descent rates are a few m/s
d_filter_tau_z: 0.1            # [0, 1] s [dyn]
                               #   why: a low-pass slower than ~3x the latency removes the D term
integral_zone_z: 0.3           # [0.001, 20] m [dyn]
                               #   why: no height error exceeds the 20 m cruise height bound
feedforward_gain: 1.0          # [0, 1.5], fraction of the pad velocity (vehicle + relative) fed forward [dyn]
                               #   why: 1 feeds the pad's own velocity; above 1.5 the feed-forward alone overshoots by half
accel_feedforward_s: 0.3       # [0, 2] s, lead: the pad's acceleration (the filter's, else a 2 s fit) x this is fed
                               #   forward too, for pads on curves (0 = off) [dyn]
                               #   why: the lead covers the velocity loop and filter lag (<= ~1.1 s measured); longer feeds the fit's noise
identify_response: true        # identify the vehicle's velocity response online (first-order lag tau + dead
                               #   time, from the setpoints and mavros' velocity) and lead by tau + dead time
                               #   instead of accel_feedforward_s (which stays the lead until identified)
disturbance_observer_tau_s: 0.3 # [0, 5] s, low-pass of the velocity-disturbance observer: what the vehicle does on
                               #   top of its identified response (a gust its autopilot has not rejected yet) is
                               #   taken off the tracking command (0 = off; runs once the response is identified);
                               #   faster rejects more of a gust (residue T s / (T s + 1)) but amplifies the velocity
                               #   noise by tau / T and feeds back what the first-order model misses: 0.3 s took
                               #   gusty.yaml's descent RMS from 5.4 to 3.6 cm with paper.yaml unchanged (docs/results.md)
                               #   why: 0 is off; gusts correlate over ~2 s, an observer slower than 5 s rejects none of them
disturbance_limit: 0.5         # [0, 2] m/s, bound of the disturbance taken off
                               #   why: the autopilot rejects steady wind itself: a residue above 2 m/s is a wrong model
disturbance_accel_tau_s: 0.1   # [0, 5] s, low-pass of the observer while mavros/imu/data is fresh: the velocity's
                               #   derivative is the accelerometer's (rotated to ENU), not a difference of noisy
                               #   velocities, so the observer runs faster (0 = velocity only, as before)
                               #   why: 0 is velocity only; as disturbance_observer_tau_s, slower than 5 s rejects no gust
disturbance_accel_crossover_s: 1.0 # [0.05, 20] s, complementary filter of the velocity and the accelerometer: the
                               #   velocity below 1/this, the accelerometer above it, its bias (attitude error) removed
                               #   why: below 0.05 s the velocity's noise passes at the control rate; an attitude bias drifts over tens of seconds, a crossover beyond 20 s no longer follows it
tracking_damping: 0.8          # [0, 2], damping ratio the horizontal PID keeps once the response is identified
                               #   (T = tau + dead time): kp_xy is raised to the stiffest gain it allows,
                               #   (1 + 0.8)^2 / (4 zeta^2 T), at most 2.1, and kd_xy to 2 zeta sqrt(kp T) - 1, at
                               #   most 0.8; neither is lowered (0 = off, kp_xy and kd_xy as configured); the gains
                               #   in force are in landing_fsm/status (kp_xy, kd_xy). T 1 s: kp 1.27, kd 0.8; T 0.6 s:
                               #   kp 2.1, the most (pi/(4 x 0.37 s), the delay's well-damped gain). An acceleration
                               #   the feed-forward misses leaves T a / kp
                               #   why: 0 is off; above 1 the loop is overdamped and slower for no gain in overshoot
pbvs_gain_zero: 2.0            # [0.01, 4.2] 1/s, visp_pbvs vpAdaptiveGain at zero error [dyn]
                               #   why: PBVS is a P loop v = -lambda e: unstable above pi/(2 tau) = 4.2 with tau = 0.37 s
pbvs_gain_inf: 0.8             # [0.01, 4.2] 1/s, visp_pbvs gain for large errors [dyn]
                               #   why: as pbvs_gain_zero
pbvs_gain_slope: 8.0           # [0.01, 100] 1/(s m), visp_pbvs gain slope at zero error [dyn]
                               #   why: above 100 the gain falls from lambda_0 to lambda_inf within ~1-4 cm, inside the estimate's noise

# --- Tracking -> descent -----------------------------------------------------------
hover_height: 2.0              # [0.5, 20] m, h of eq. 20 [dyn]
                               #   why: as cruise_height: the tag must stay decodable
track_tolerance: 0.15          # [0.01, 2] m, |e_xy| to start descending [dyn]
                               #   why: 1 cm is the estimate's noise; 2 m is off a pad
track_height_tolerance: 0.3    # [0.01, 5] m, |height - h| to start descending [dyn]
                               #   why: 1 cm is the rangefinder's noise
track_dwell_s: 1.0             # [0, 10] s inside both tolerances before DESCENDING [dyn]
                               #   why: a few camera frames; > 10 s never descends on a moving pad
align_settle_responses: 20.0   # [3, 200], TRACKING gives up (align_timeout -> retry) after track_dwell_s +
                               #   2 x its initial error / the closing speed + this many response times (tau + dead)
                               #   why: a well-damped loop settles in ~4 response times; 200 is minutes of a fast vehicle
descent_rate_min: 0.2          # [0.01, 3] m/s; rate = min(min + per_m * height, max) [dyn]
                               #   why: vertical descent above ~2-3 m/s enters the vortex ring state (PX4 MPC_Z_VEL_MAX_DN 1.5)
descent_rate_per_m: 0.25       # [0, 3] 1/s [dyn]
                               #   why: a rate schedule, capped by descent_rate_max
descent_rate_max: 0.6          # [0.01, 3] m/s [dyn]
                               #   why: vortex ring state above ~2-3 m/s vertical descent
descent_tolerance_min: 0.05    # [0.005, 1] m; tolerance = min(min + per_m * height, track_tolerance) [dyn]
                               #   why: 5 mm is the estimate's noise at the pad
descent_tolerance_per_m: 0.05  # [0, 1] m/m [dyn]
                               #   why: 1 m per metre of height is a 45 deg cone
descent_exit_factor: 1.5       # [1, 5], back to TRACKING when |e_xy| > factor * tolerance ... [dyn]
                               #   why: a hysteresis factor
descent_exit_s: 0.3            # [0, 5] s ... for this long (a jump of the estimate is not a drift) [dyn]
                               #   why: a few camera frames of a jumping estimate

# --- Touchdown -------------------------------------------------------------------
touch_height: 0.4              # [0.05, 2] m, h_touch: TOUCHDOWN below it (or when the tag is lost below it) [dyn]
                               #   why: the blind final metres: the tag leaves the view below ~0.25 m
touchdown_rate: 0.3            # [0.05, 1.5] m/s descent in TOUCHDOWN while aligned, and DESCENDING's least rate
                               #   below blind_height (flown on the prediction: shorter is better); >= 2 x landed_speed [dyn]
                               #   why: contact at 1.5 m/s equals an 11 cm free drop (PX4 MPC_LAND_SPEED 0.7)
disarm_height: 0.12            # [0, 1] m, disarm at/below this height (or when landed) ...; set just above the
                               #   height read standing on the pad (rangefinder offset, gear; sim: 0.1) [dyn]
                               #   why: just above the height read standing on the pad
disarm_max_error: 0.12         # [0.005, 1] m ... if |e_xy| <= this ... [dyn]
                               #   why: the pad's half width (1 m pad: 0.5 m)
disarm_max_rel_speed: 0.3      # [0.01, 2] m/s ... and the relative horizontal speed <= this [dyn]
                               #   why: landing gear slides/tips beyond ~1-2 m/s
touchdown_max_error: 0.2       # [0.01, 2] m, larger (dead-reckoned) error in TOUCHDOWN -> retry [dyn]
                               #   why: beyond the pad's size the touchdown is unsafe
pad_edge_drop: 0.15            # [0, 5] m, the surface under the rangefinder farther than the estimate's pad by more
                               #   than this (LandingTarget.surface_drop, the range's innovation), in DESCENDING /
                               #   TOUCHDOWN: the beam crossed the edge of a raised pad to the ground, the vehicle is
                               #   off the pad -> retry (left_the_pad; 0 = off)
                               #   why: 0 is off; 15x a 1 cm rangefinder's noise, below the height of a pad on a car or trailer
touchdown_timeout_s: 4.0       # [0.5, 60] s in TOUCHDOWN without a safe disarm -> retry
                               #   why: TOUCHDOWN lasts touch_height/touchdown_rate, ~1-3 s
landed_speed: 0.05             # [0.005, 0.5] m/s, |vz| below this in TOUCHDOWN counts as standing on the pad
                               #   why: the vertical speed noise of a vehicle at rest
landed_time_s: 0.3             # [0.05, 5] s of standing still to count as landed
                               #   why: a few velocity samples
disarm_timeout_s: 3.0          # [0.5, 30] s after the first disarm request without disarm -> HOLD
                               #   why: a disarm takes < 1 s
max_retries: 3                 # [0, 10] fallbacks to UWB_GUIDANCE before retries_spent_action (an integer) [dyn]
                               #   why: each retry flies the whole approach again
retries_spent_action: follow   # follow: FOLLOW the pad on UWB at the search height (a moving pad is not left
                               #   behind; the operator decides); hold: HOLD in place; land: HOLD and ask the
                               #   autopilot to land in place (land_mode)
land_mode: AUTO.LAND           # custom_mode for retries_spent_action land (PX4: AUTO.LAND)
follow_timeout_s: 300.0        # [0, 3600] s in FOLLOW before HOLD (follow_timeout)
                               #   why: FOLLOW waits for the operator; an hour is a battery
acquire_timeout_s: 20.0        # [1, 300] s in UWB_GUIDANCE over the pad (inside the camera footprint at the
                               #   search height) without a detection -> retry (tag_not_found)
                               #   why: a few camera frames find a decodable tag in the footprint; 5 min is a lost mission

# --- HOLD ------------------------------------------------------------------------
hold_climb_rate: 0.0           # [0, 5] m/s climb on entering HOLD (0 = hold height), <= max_up_speed [dyn]
                               #   why: multirotor climb rates are a few m/s; <= max_up_speed
hold_climb_s: 2.0              # [0, 30] s the climb lasts
                               #   why: a climb of at most climb_rate x 30 s

# --- Command limits (every state and law; a lowered limit acts at once) -------------
max_horizontal_speed: 2.5      # [0.05, 15] m/s, norm of the horizontal setpoint [dyn]
                               #   why: a multirotor's horizontal speed limit is ~15 m/s (PX4 MPC_XY_VEL_MAX 12)
max_up_speed: 1.0              # [0.05, 5] m/s [dyn]
                               #   why: multirotor climb rates are a few m/s (PX4 MPC_Z_VEL_MAX_UP 3)
max_down_speed: 1.0            # [0.05, 3] m/s [dyn]
                               #   why: vertical descent above ~2-3 m/s enters the vortex ring state (PX4 MPC_Z_VEL_MAX_DN 1.5)
max_accel: 3.0                 # [0.1, 9.8] m/s^2, slew limit of the setpoint vector [dyn]
                               #   why: slew <= 1 g: a horizontal 1 g needs 45 deg of tilt (PX4 MPC_ACC_HOR_MAX 5)
