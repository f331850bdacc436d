# tag_servo nodelet / tag_servo_node private parameters (~name), with their defaults.
# Units: m, s, rad unless the name says deg or px.

# --- landing board -------------------------------------------------------------------
board_file: ""            # YAML board (see landing_board.yaml); empty = the single tag below. Its
                          # pad_size is the pad's extent that pad_estimator takes a range over for the
                          # pad's height (PadMeasurement.surface_radius); a single tag gives only its
                          # printed square, so give a board (one tag and pad_size) for a larger pad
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
# --- output --------------------------------------------------------------------------
base_frame: base_link             # body frame the IMU attitude is for
stabilized_frame: base_stabilized # published as base_link -> base_stabilized
camera_frame: camera_optical_frame  # used when an image's header.frame_id is empty
pad_frame: landing_pad    # child frame of the published camera -> pad transform
level_axes_frame: map     # frame_id of tag_servo/pad_measurement: the frame whose axes the IMU's
                          # attitude is in (ENU; mavros' map), the level frame's axes
publish_stabilized_tf: true  # publish base_link -> base_stabilized from mavros/imu/data

# --- input timing ----------------------------------------------------------------------
input_wait: 0.3           # s (wall), in [0, 1]: how long an image waits for the IMU sample at or
                          # after its capture (it may still be in flight)
input_max_gap: 0.1        # s, the longest IMU interval interpolated across (a dropout)
max_future_stamp: 0.5     # s, in [0.001, 1]: IMU stamps further ahead of now are refused (clock
                          # jumps); twice the clock lag of a loaded replay (0.26 s)
