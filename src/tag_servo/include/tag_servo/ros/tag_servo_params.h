// tag_servo's private parameters (documented with unit and default in
// config/tag_servo.yaml), read and validated in one place so that a bad value refuses
// the start-up, naming its key, instead of surfacing in flight.
#pragma once

#include <ros/node_handle.h>

#include <string>

#include "tag_servo/pad_board.h"
#include "tag_servo/pad_detector.h"

namespace tag_servo {

struct TagServoParams {
  PadBoard board;                  // ~board_file, or the single ~tag_id / ~tag_size of ~tag_family
  PadDetectorConfig pad_detector;  // detector, ROI and pose options
  std::string base_frame = "base_link";
  std::string stabilized_frame = "base_stabilized";
  std::string camera_frame = "camera_optical_frame";
  std::string pad_frame = "landing_pad";
  std::string level_axes_frame = "map";
  bool publish_stabilized_tf = true;
  double input_wait_s = 0.3;
  double max_future_stamp_s = 0.5;
  double input_max_gap_s = 0.1;
};

// Reads every parameter of `pnh` (unset ones keep the documented default). Throws
// std::invalid_argument whose message starts with "~<key>" for a value of the wrong type
// (never silently the default), out of range, a board file that cannot be loaded, or a
// combination PadDetector refuses.
TagServoParams loadTagServoParams(const ros::NodeHandle& pnh);

}  // namespace tag_servo
