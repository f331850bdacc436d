# Filtered state of the landing pad relative to the vehicle.
std_msgs/Header header            # stamp = time the state is valid for (predicted to now), frame_id = base_stabilized
bool visible                      # a detection was fused within the visibility timeout
float64 age                       # s since the capture stamp of the last fused detection
geometry_msgs/Point position      # m, pad centre relative to the vehicle, base_stabilized (z < 0: pad below)
geometry_msgs/Vector3 velocity    # m/s, pad velocity relative to the vehicle, base_stabilized (z = 0 unless estimated)
float64[36] covariance            # of (x y z vx vy vz), row-major, m^2 and (m/s)^2
