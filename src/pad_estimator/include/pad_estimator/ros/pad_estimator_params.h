// pad_estimator's private parameters (documented with unit and default in
// config/pad_estimator.yaml), read and validated in one place so that a bad value refuses
// the start-up, naming its key, instead of surfacing in flight.
#pragma once

#include <ros/node_handle.h>

#include <string>

#include "pad_estimator/pad_estimator.h"

namespace pad_estimator {

// The nodelet's own (not the estimator's) parameters.
struct EstimatorNodeParams {
  double target_rate_hz = 50.0;
  std::string level_axes_frame = "map";
  double max_future_stamp_s = 0.5;
  std::string uwb_frame = "uwb";  // frame_id of uwb/pose and pad/uwb/pose (ENU axes)
  bool use_rangefinder = true;    // fuse mavros/distance_sensor/rangefinder
};

// Reads every parameter of `pnh` (unset ones keep the documented default). Throws
// std::invalid_argument whose message starts with "~<key>" for a value of the wrong type
// (never silently the default) or out of range.
EstimatorConfig loadEstimatorParams(const ros::NodeHandle& pnh, EstimatorNodeParams* node);

}  // namespace pad_estimator
