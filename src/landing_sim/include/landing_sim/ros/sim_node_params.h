// landing_sim_node's private parameters (documented with unit and default in
// config/landing_sim.yaml), read and validated before the simulator starts: a bad value
// refuses the start, naming its key (it used to be replaced by the default with an error
// line that scrolled away in a launch's output, and the trial then ran on other values).
#pragma once

#include <ros/node_handle.h>

#include <map>
#include <string>

#include "landing_sim/scenario.h"

namespace landing_sim {

struct SimNodeParams {
  int seed = -1;                   // >= 0 overrides the scenario's seed
  double real_time_factor = 0.0;   // 0 = as fast as possible
  double physics_rate_hz = 200.0;  // Hz, >= every sensor and control rate
  bool lockstep = true;
  double lockstep_timeout_s = 0.5;                  // s (wall)
  double control_rate_hz = 30.0;                    // Hz, the stack's setpoint rate
  double wait_for_stack_s = 30.0;                   // s (wall)
  std::map<std::string, int> wait_for_subscribers;  // topic -> subscribers to wait for
  bool publish_clock = true;
  double clock_start_s = 100.0;  // s, ROS time of simulated t = 0
  double imu_rate_hz = 100.0;
  double telemetry_rate_hz = 30.0;
  double marker_rate_hz = 5.0;
  bool exit_on_result = true;
  double linger_s = 2.0;  // s (wall)
};

// The topics ~wait_for_subscribers may name.
const char* const kWaitableTopics[] = {"camera/image_raw", "sim/landing_result", "mavros/state",
                                       "uwb/ranges", "pad/uwb/ranges"};

// Reads every parameter of `pnh` (unset ones keep the documented default) and checks the
// rates against the scenario's sensors. Throws std::invalid_argument whose message starts
// with "~<key>" for a value of the wrong type or out of range.
SimNodeParams loadSimNodeParams(const ros::NodeHandle& pnh, const Scenario& scenario);

}  // namespace landing_sim
