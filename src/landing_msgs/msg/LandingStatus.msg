# State of the landing state machine, published at the control rate.
std_msgs/Header header
string state                      # IDLE, UWB_GUIDANCE, TRACKING, DESCENDING, TOUCHDOWN, DONE, HOLD, FOLLOW
string reason                     # why the last transition happened
float64 error_x                   # m, horizontal error in base_stabilized (NaN when unknown)
float64 error_y                   # m
float64 height                    # m above the pad (NaN when unknown)
uint32 retries                    # times the landing fell back to UWB guidance
float64 time_in_state             # s
float64 target_age                # s since the last tag_servo/target (NaN if never)
float64 uwb_age                   # s since the last uwb/pose (NaN if never)
geometry_msgs/Vector3 command     # m/s, last velocity setpoint sent, ENU (map frame)
# Thresholds in force, derived from tag_servo/board_visibility, the target's covariance and
# the identified vehicle response (docs/architecture.md, "Derived thresholds"):
float64 search_height             # m above the pad, UWB_GUIDANCE / FOLLOW
float64 hover_height              # m above the pad, TRACKING
float64 blind_height              # m, below it a lost tag is expected (descent on the prediction)
float64 align_tolerance           # m, |e_xy| to start descending
float64 lead                      # s, the pad's acceleration x this is fed forward
bool response_identified          # lead = vehicle_tau + vehicle_dead_time, identified online
float64 vehicle_tau               # s, first-order lag of the vehicle's velocity response
float64 vehicle_dead_time         # s, its dead time
float64 kp_xy                     # (m/s)/m, horizontal proportional gain in force: kp_xy raised with
                                  # the identified response to the stiffest tracking_damping allows (pid only)
float64 kd_xy                     # s, horizontal derivative gain in force: kd_xy raised to keep
                                  # tracking_damping with the identified response (pid only)
geometry_msgs/Vector3 velocity_disturbance  # m/s ENU, taken off the tracking command: what the
                                  # vehicle does on top of its identified response (z = 0)
