# Filtered state of the landing pad relative to the vehicle.
std_msgs/Header header            # stamp = time the state is valid for (predicted to now), frame_id = base_stabilized
bool visible                      # a detection was fused within the visibility timeout
float64 age                       # s since the capture stamp of the last fused detection
geometry_msgs/Point position      # m, pad centre relative to the vehicle, base_stabilized (z < 0: pad below)
geometry_msgs/Vector3 velocity    # m/s, pad velocity relative to the vehicle, base_stabilized (z = 0 unless estimated)
geometry_msgs/Vector3 pad_velocity  # m/s, the pad's own velocity, base_stabilized axes: `velocity` plus the
                                  # vehicle velocity the filter used at the stamp (the relative velocity carries
                                  # that sample's noise, which cancels only against the same sample). landing_fsm
                                  # dead-reckons and feeds forward a blind pad with it (docs/results.md, 2026-12-23)
geometry_msgs/Vector3 acceleration  # m/s^2, the pad's own acceleration, base_stabilized: the filter's Singer
                                  # state plus the turn, pad_yaw_rate x pad_velocity
bool acceleration_estimated       # false: the filter carries neither (pad_accel_std and pad_yaw_rate_std 0); acceleration = 0
bool heading_estimated            # the filter estimates the pad's heading (pad_yaw_rate_std > 0) and has measured it
float64 pad_yaw                   # rad, the pad's x axis from base_stabilized's x, counter-clockwise; 0 unless heading_estimated
float64 pad_yaw_rate              # rad/s, the pad's turn rate (counter-clockwise); 0 unless heading_estimated
float64[36] covariance            # of (x y z vx vy vz), row-major, m^2 and (m/s)^2
