// The node's parameters, read and checked once for every front end: uwb_localizer_node
// converts its private namespace (XmlRpc) into a ParamValue, uwb_localizer_replay and
// uwb_localizer_calibrate their YAML files; both then call readNodeParameters(), so a file
// means the same to all and a bad value is refused with the same message, naming its key.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "uwb_localizer/fix_pipeline.h"

namespace uwb_localizer {

// A parameter tree as the ROS parameter server or a YAML file holds it.
struct ParamValue {
  enum class Type { kNone, kBool, kInt, kDouble, kString, kList, kMap };
  Type type = Type::kNone;
  bool boolean = false;
  long integer = 0;
  double real = 0.0;
  std::string text;
  std::vector<ParamValue> list;
  std::map<std::string, ParamValue> map;

  // The entry `key` of a map, or null.
  const ParamValue* find(const std::string& key) const;
};

struct NodeParameters {
  std::vector<Anchor> anchors;
  PipelineOptions pipeline;
  std::string frame_id = "uwb";
  double max_stamp_age = 1.0;     // s, 0 = off
  double max_future_stamp = 0.5;  // s
  // The height_prior topic's Range: z (frame uwb) = range + offset, with this sigma.
  double height_prior_offset = 0.0;  // m
  double height_prior_std = 0.05;    // m
};

// Reads the parameters from `root` (a map; unset keys keep their documented defaults) and
// checks them: "" or the problem, naming the key ("parameter ~max_outliers has the wrong
// type (>= 0)"). `anchors` must be present.
std::string readNodeParameters(const ParamValue& root, NodeParameters* parameters);

// The anchors from a map {ID: [x, y, z]} or {ID: {position: [x, y, z], bias: b}} (the
// calibrated form, bias in m, the range reads that much too long): "" or the problem,
// naming the entry.
std::string readAnchors(const ParamValue& map, std::vector<Anchor>* anchors);

}  // namespace uwb_localizer
