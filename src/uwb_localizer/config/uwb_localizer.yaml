# uwb_localizer_node parameters (private, ~name). Values shown are the defaults.
# Load with: <rosparam command="load" file="$(find uwb_localizer)/config/uwb_localizer.yaml" />
# then your own file with the surveyed `anchors` (launch/config/vehicle/uwb_localizer.yaml).

# Anchor antenna positions, map {ID: [x, y, z]} in metres, frame `uwb` (ENU), or, with a
# calibrated range bias (m; the anchor's ranges read that much too long, an uncalibrated
# antenna delay; uwb_localizer_calibrate writes this form), {ID: {position: [x, y, z],
# bias: b}}. IDs match
# landing_msgs/UwbRange.anchor_id (the simulator names them A0, A1, ... in scenario order).
# Required; the node exits with a fatal error if it is missing, not a map, an entry is not 3
# finite numbers, or the anchors are fewer than 3 or collinear. Deliberately not set here:
# roslaunch merges a map loaded over another key by key, so anchors in this file would
# survive next to yours as phantom anchors (in the layout check, the markers and a
# mismatched ID's fix). Example, the paper scenario's layout:
# anchors:
#   A0: [-10.0, -10.0, 0.2]
#   A1: [10.0, -10.0, 2.5]
#   A2: [10.0, 10.0, 0.2]
#   A3: [-10.0, 10.0, 2.5]
#   A4: [0.0, -12.0, 1.5]
#   A5: [0.0, 12.0, 1.0]

# Solver: "ml" (paper eq. 2-7 linear WLS, then Levenberg-Marquardt maximum-likelihood
# refinement, covariance = inverse Fisher information) or "paper_wls" (the paper's
# weighted least squares only, covariance (G_a^T Q^-1 G_a)^-1).
method: ml

# 1-sigma range noise (m) used for ranges whose range_std is 0. > 0.
default_range_std: 0.10

# frame_id of the published uwb/pose and of the anchor markers.
frame_id: uwb

# Ranges above this (m) are dropped as absurd. > 0.
max_range: 100.0

# Messages whose stamp is older than this (s) relative to ros::Time::now() are dropped as
# stale; 0 disables the check. Zero stamps and stamps not after the last message's are
# always dropped (out of order).
max_stamp_age: 1.0

# Messages stamped more than this (s) ahead of ros::Time::now() are dropped (a throttled
# warning, counted in diagnostics): accepting one would make every later, correct message
# look out of order. When the last accepted stamp is more than this ahead of now, the clock
# went back (a bag looped, a simulation restarted): the node resets its timeline, last fix,
# height prior and smoother and takes the message. Independent of max_stamp_age. > 0.
# 0.5 s: twice the clock lag a subscriber showed in a loaded replay (0.26 s), and below
# the +0.9 s spoof of the bad-input probe. The same rule and value as tag_servo's.
max_future_stamp: 0.5

# Outlier / NLOS rejection: chi-square test of the normalised range residuals; on failure
# the range whose removal leaves the most consistent subset is dropped (leave-one-out
# consensus), up to max_outliers times while a redundant range remains. If the test still
# fails, no fix is published for that message.
reject_outliers: true
outlier_threshold_sigma: 3.0   # one-sided Gaussian-equivalent threshold of the test (sigmas), > 0
max_outliers: 2                # >= 0

# An anchor layout whose RMS spread off its best-fit plane is below this (m) is treated as
# coplanar: z is then known only up to the mirror across the plane. >= 0.
planarity_tolerance: 0.05

# The side of the anchors' plane. Coplanar anchors give two mirror-image solutions, nearly
# coplanar ones (such as the paper's) a second, mirrored minimum. Each fix decides its side
# afresh, in this order: (1) the likelihood - the two minima's chi-square over the ranges
# and the height measurement, when there is one - if they differ by at least
# mirror_ambiguity_chi2; (2) for a tie, plane_side: "above" (the tag never goes below the
# anchors' plane: a vehicle over floor-level anchors), "below" (a robot among anchors on
# poles) or "either"; (3) the previous fix (a tie and plane_side "either"); (4) the lower
# residual (nearly coplanar) or no fix (coplanar). The previous fix never overrides a clear
# answer: a wrong side would stick. ("Above" is the side of the plane's normal pointing up;
# a vertical plane has no above.) The former boolean assume_above_plane (true = above,
# false = either) is still read; setting both is refused.
plane_side: above
mirror_ambiguity_chi2: 4.0     # chi-square difference under which two minima tie, >= 0

# The previous fix breaks a tie for this long (s). >= 0.
last_fix_timeout: 1.0

# Optional height measurement: sensor_msgs/Range on topic `height_prior` (remap it, e.g. to
# mavros/distance_sensor/rangefinder). z (frame uwb) = range + height_prior_offset, fused in
# the fit as one more residual with height_prior_std (so it also makes z observable, which
# nearly coplanar anchors do not), and dropped by the outlier test like a range when it
# disagrees with them (the rangefinder over the pad instead of the ground beside it).
height_prior_timeout: 0.5      # s, max |stamp difference| to the ranges, >= 0
height_prior_offset: 0.0       # m, z of the ground under the vehicle in frame uwb minus the sensor-to-tag height
height_prior_std: 0.05         # m, 1-sigma of that z (rangefinder noise and the ground's unevenness), > 0

# A fixed height (m, frame uwb) fused the same way when no recent height_prior message
# exists, e.g. the pad's tag height for the `pad` instance; .nan (or unset) = none.
static_height_prior: .nan
static_height_prior_std: 0.05  # m, > 0

# Per-anchor range biases (uncalibrated antenna delays: real ranges read 0.1-0.35 m long).
# The bias in ~anchors (calibrated, default 0) is removed from every range. With
# estimate_range_bias each anchor's bias is also estimated online, a slowly drifting state
# learnt from the residuals with the position eliminated (README "Range biases"); the
# estimates and their std are on diagnostics, with the anchors not yet observed (a single
# place gives only ranges-minus-3 constraints: move through the anchors' field). The fix's
# covariance then includes the biases' uncertainty.
estimate_range_bias: false
range_bias_prior_std: 0.3      # m, 1-sigma of a bias around the calibrated one before data, > 0
range_bias_random_walk: 0.002  # m/sqrt(s), drift of a bias (temperature), >= 0

# The covariance is scaled by the variance factor the residuals show against the ranges'
# sigmas (chi-square / degrees of freedom, averaged over noise_time_constant, applied once
# 20 degrees of freedom are in), so that it stays consistent when the configured sigma is
# not the driver's real noise.
adapt_range_noise: true
noise_time_constant: 30.0      # s, > 0

# Constant-velocity Kalman smoothing of the published fix (off: one raw fix per message).
smoothing: false
smoothing_acceleration_std: 1.0   # m/s^2, unmodelled acceleration, > 0
smoothing_reset_timeout: 1.0      # s, a longer gap between fixes restarts the smoother, > 0
