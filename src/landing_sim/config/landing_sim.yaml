# Private parameters of landing_sim_node (defaults shown). Load with
# <rosparam command="load" file="$(find landing_sim)/config/landing_sim.yaml"/>
# inside the node tag, then set ~scenario.

# scenario: ""              # required: path of a scenario YAML file (config/scenarios/ of this package)
seed: -1                    # overrides the scenario's seed when >= 0
real_time_factor: 0.0       # in [0, 1000]: 0 = as fast as possible, 1 = real time, k = k times real time
physics_rate_hz: 200.0      # Hz in [50, 5000], physics step; must be >= every sensor rate (checked at start)
lockstep: true              # wait for the stack (docs/integration.md, lockstep)
lockstep_timeout_s: 0.5     # s (wall), longest wait for a setpoint or a detection
control_rate_hz: 30.0       # Hz, the stack's setpoint rate (must not exceed it)
wait_for_stack_s: 30.0      # s (wall), hold the clock at start until a cmd_vel publisher appears
                            # and the wait_for_subscribers are connected
wait_for_subscribers: {}    # {topic: n}: also wait for n subscribers on these of our topics
                            # (camera/image_raw, sim/landing_result, mavros/state, uwb/ranges,
                            # pad/uwb/ranges), e.g. a rosbag recorder started with the sim
publish_clock: true         # false: a second simulator on the roscore (another vehicle) follows
                            # the first one's /clock, starts its trial at the ROS time its stack
                            # is connected and runs without lockstep
clock_start_s: 100.0        # s, ROS time of simulated t = 0 (keeps stamps far from 0)
imu_rate_hz: 100.0          # Hz, mavros/imu/data
telemetry_rate_hz: 30.0     # Hz, local pose/velocity, tf map->base_link, ground truth; state at a third of it
marker_rate_hz: 5.0         # Hz, sim/markers
exit_on_result: true        # shut down linger_s after publishing sim/landing_result
linger_s: 2.0               # s (wall), clock keeps running after the result
