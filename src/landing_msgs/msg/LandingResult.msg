# Outcome of one simulated landing, from ground truth (published by landing_sim).
std_msgs/Header header            # stamp = touchdown (or give-up) time
bool success                      # on the pad, disarmed, touchdown slower than the limit
string reason                     # e.g. "landed", "missed the pad", "timeout after 120 s"
float64 error_x                   # m, vehicle centre minus tag centre, pad frame
float64 error_y                   # m
float64 touchdown_speed           # m/s, vertical speed at contact
float64 flight_time               # s from start to touchdown
# Safety facts of the trial (the fault campaign's "unsafe" criteria):
float64 disarm_height             # m, gear above the surface when disarmed in the air; NaN = never
uint32 setpoint_timeouts          # OFFBOARD left because setpoints stopped (autopilot timeout)
uint32 offboard_requests_after_takeover  # OFFBOARD asked for after the pilot took over
