# One measurement as pad_estimator met it (pad_estimator/innovations), for tuning: a
# consistent filter gives a NIS whose mean is `dof` (chi-square), as PX4's
# estimator_innovations. Published for every measurement, fused or not.
std_msgs/Header header            # stamp = the measurement's (capture) stamp
uint8 source                      # LandingTarget.SOURCE_*
string result                     # fused, started, restarted, gated, stale, duplicate, invalid,
                                  # no_estimate (a height before any estimate), held_off (a UWB
                                  # fix that corrected its bias only), off_pad (a range whose beam
                                  # may have met the surface beside the pad), unconfirmed (a first
                                  # tag pose on UWB's estimate, awaiting a second)
uint32 dof                        # measured components: 3 (tag pose, UWB fix), 1 (height)
float64[] innovation              # measurement minus the filter's prediction at the stamp
float64[] innovation_variance     # diagonal of the innovation covariance S
float64 nis                       # innovation' S^-1 innovation (NaN when not compared: a start)
float64 gate                      # the source's gate on nis
