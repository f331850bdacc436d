# Filtered state of the landing pad relative to the vehicle.
std_msgs/Header header            # stamp = time the state is valid for (predicted to now), frame_id = base_stabilized
bool visible                      # a detection was fused within the visibility timeout
float64 age                       # s since the capture stamp of the last fused detection
geometry_msgs/Point position      # m, pad centre relative to the vehicle, base_stabilized (z < 0: pad below)
geometry_msgs/Vector3 velocity    # m/s, pad velocity relative to the vehicle, base_stabilized (z = 0 unless estimated)
geometry_msgs/Vector3 pad_velocity  # m/s, the pad's own velocity, base_stabilized axes: `velocity` plus the
                                  # vehicle velocity the filter used at the stamp (the relative velocity carries
                                  # that sample's noise, which cancels only against the same sample). For tuning
                                  # and issue 12; landing_fsm does not use it yet (docs/results.md, 2026-12-18)
geometry_msgs/Vector3 acceleration  # m/s^2, the pad's own acceleration, base_stabilized (the filter's Singer state)
bool acceleration_estimated       # false: the filter carries no acceleration (pad_accel_std 0); acceleration = 0
float64[36] covariance            # of (x y z vx vy vz), row-major, m^2 and (m/s)^2
