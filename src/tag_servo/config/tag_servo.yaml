# tag_servo nodelet / tag_servo_node private parameters (~name), with their defaults.
# Units: m, s, rad unless the name says deg or px.

# --- landing board -------------------------------------------------------------------
board_file: ""            # YAML board (see landing_board.yaml); empty = the single tag below
tag_family: tag36h11      # tag36h11, tag25h9, tag16h5, tagCircle21h7 (+ tagStandard41h12 when ViSP has
                          # VISP_HAVE_APRILTAG_BIG_FAMILY, Debian's does not); board_file overrides
tag_id: 0                 # id of the single landing tag (when board_file is empty)
tag_size: 0.38            # m, black-square edge of the single landing tag

# --- detector (vpDetectorAprilTag) ---------------------------------------------------
decimate: 2.0             # quad decimation in [1, 16]: faster; 1 finds smaller (farther) tags
quad_sigma: 0.0           # px in [0, 10], Gaussian blur before quad detection (0 = none; helps noisy images)
threads: 1                # detector threads, in [1, 64]
refine_edges: true        # snap quad edges to image gradients (sub-pixel corners)

# --- ROI tracking ----------------------------------------------------------------------
use_roi: true             # search the region predicted from the last detections first
roi_margin: 0.25          # fraction of the predicted board box added on every side
roi_margin_px: 16         # px added on every side on top of roi_margin
roi_max_age: 0.5          # s, older detections do not predict a ROI (full frame)
roi_full_resolution_below_px: 60.0  # px, inside the ROI detect undecimated when the largest tag is predicted smaller

# --- pose and flip resolution --------------------------------------------------------
flip_residual_ratio: 3.0  # a planar solution is plausible if residual <= ratio * best + flip_residual_px;
flip_residual_px: 0.5     # px   ... among plausible ones the one with the pad normal closest to up wins
max_tilt_deg: 35.0        # deg, reject poses whose pad normal is further than this from up (IMU)
max_residual_px: 3.0      # px, reject fused poses with a larger RMS corner reprojection error
pixel_noise_px: 0.5       # px, corner noise floor of the measurement covariance model
level_pad: true           # hold the pad normal on the IMU's up when the corners agree (far tags' tilt is poor)

# --- board visibility (tag_servo/board_visibility, latched; landing_fsm's heights) -------
min_tag_px: 16.0          # px in [4, 200], smallest black-square edge decoded at ~decimate 2: 2 px
                          # per bit of tag36h11's 8-bit square; sets BoardVisibility.detect_height
                          # and the smallest tag whose absence the cross-check below counts
missing_tag_ratio: 2.0    # 0 (off) or [1, 100]: refuse a board pose that puts a tag of at least
                          # max(min_tag_px, ratio x the largest found tag's edge) wholly inside
                          # the searched image where none was found. Why: tag16h5 decodes false
                          # small tags in noise, each one a target UWB then rejects, and each
                          # rejection cost a retry; 2 so that glare on one tag is not taken for it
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
reset_timeout: 2.0        # s without a fused detection: the estimate is dropped (publishing stops)
confirm_window: 0.5       # s in [0, history]: a new estimate is published once a second detection
                          # fits the first within this; else it starts over on the newer one
                          # (0 = off: the first detection is published at once). Why:
                          # one tag16h5 false detection otherwise became a target (landing_fsm
                          # acquired it, UWB refused it, a retry was spent); 0.5 s = two frames at
                          # 5 Hz with one missed; relative speeds up to sqrt(gate_chi2) x
                          # initial_velocity_std (4 m/s) confirm

# --- output --------------------------------------------------------------------------
visibility_timeout: 1.0   # s, LandingTarget.visible while the last fused capture is younger
target_rate: 50.0         # Hz, tag_servo/target timer rate, in [30, 1000]
base_frame: base_link             # body frame the IMU attitude is for
stabilized_frame: base_stabilized # published as base_link -> base_stabilized; target frame
camera_frame: camera_optical_frame  # used when an image's header.frame_id is empty
pad_frame: landing_pad    # child frame of the published camera -> pad transform
publish_stabilized_tf: true  # publish base_link -> base_stabilized from mavros/imu/data

# --- input timing ----------------------------------------------------------------------
input_wait: 0.3           # s (wall), in [0, 1]: how long an image waits for the IMU sample and
                          # vehicle velocity at or after its capture (they may still be in flight)
input_max_gap: 0.1        # s, the longest IMU / velocity interval interpolated across (a dropout)
max_future_stamp: 0.5     # s, in (0, history): IMU / velocity stamps further ahead of now are
                          # refused (clock jumps); twice the clock lag of a loaded replay (0.26 s)
