# State of the landing state machine, published at the control rate.
std_msgs/Header header
string state                      # IDLE, UWB_GUIDANCE, TRACKING, DESCENDING, TOUCHDOWN, DONE, HOLD
string reason                     # why the last transition happened
float64 error_x                   # m, horizontal error in base_stabilized (NaN when unknown)
float64 error_y                   # m
float64 height                    # m above the pad (NaN when unknown)
uint32 retries                    # times the landing fell back to UWB guidance
float64 time_in_state             # s
float64 target_age                # s since the last tag_servo/target (NaN if never)
float64 uwb_age                   # s since the last uwb/pose (NaN if never)
geometry_msgs/Vector3 command     # m/s, last velocity setpoint sent, ENU (map frame)
