# One pose of the landing pad from one image (tag_servo -> pad_estimator): the pad centre
# relative to the vehicle, rotated by the IMU attitude at the capture into the level frame
# (origin: the vehicle's base_link; axes: the autopilot's map axes, ENU: x east, y north,
# z up; it does not rotate with the vehicle). Not filtered: pad_estimator fuses it at its
# capture stamp.
std_msgs/Header header          # stamp = image capture, frame_id = the axes' frame (map)
geometry_msgs/Point position    # m, pad centre minus vehicle (z < 0: the pad is below)
float64[9] covariance           # m^2, of position, row-major (the corners' noise, eq. 9 propagated)
bool has_yaw                    # the pose gives the pad's heading (its x axis is not vertical)
float64 yaw                     # rad, the pad's x axis from east, counter-clockwise
float64 yaw_variance            # rad^2
uint32 tags                     # board tags in the pose
float64 surface_radius          # m, the circle about the pad's centre that is the pad's top (half the
                                # board's pad_size, else inside its tags): pad_estimator takes a range
                                # for the pad's height only where the beam met it inside (0 = unknown)
