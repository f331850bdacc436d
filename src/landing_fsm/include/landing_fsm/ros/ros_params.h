// Reading landing_fsm's ~private parameters (config/landing_fsm.yaml documents each)
// and mapping them to and from the dynamic_reconfigure config.
#pragma once

#include <ros/node_handle.h>

#include <string>
#include <vector>

#include "landing_fsm/LandingFsmConfig.h"
#include "landing_fsm/params.h"

namespace landing_fsm {

// Options of the ROS layer itself (not of the state machine).
struct NodeOptions {
  double rate_hz = 30.0;          // Hz, setpoint stream and state machine rate
  bool auto_start = false;        // start the landing without a landing_fsm/start call
  bool control_on_target = true;  // also run a control update on every new target
  std::string frame_id = "map";   // frame of the cmd_vel setpoint
  // States in which dynamic_reconfigure changes are refused (none | descent | flight).
  // Not itself reconfigurable: a lock that a reconfigure could lift would be none.
  ReconfigureLock reconfigure_lock = ReconfigureLock::kDescent;
};

// Fills `params` and `options` (defaults from the structs); false with `error` set
// (naming the ~key) when a value has the wrong type, is unknown (controller,
// reconfigure_lock) or fails validation (range, relations: validate()).
bool loadParams(const ros::NodeHandle& pnh, Params* params, NodeOptions* options,
                std::string* error);

void applyConfig(const LandingFsmConfig& config, Params* params);
LandingFsmConfig toConfig(const Params& params);

}  // namespace landing_fsm
