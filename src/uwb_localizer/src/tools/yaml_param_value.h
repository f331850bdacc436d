// YAML files as the core's ParamValue (node_parameters.h), for the ROS-free tools: a
// scalar is typed as rosparam types it (true/false a bool, an integer an int, a number or
// .nan/.inf a double, anything else or anything quoted a string).
#pragma once

#include <string>

#include "uwb_localizer/node_parameters.h"

namespace uwb_localizer {

// Loads `path`; false with `error` on a missing file or a YAML syntax error.
bool loadYaml(const std::string& path, ParamValue* value, std::string* error);

// Writes an anchors file {anchors: {ID: {position: [x, y, z], bias: b}}} that the node loads
// with `rosparam load` (uwb_localizer_calibrate's output); `comment` goes first, as # lines.
bool writeAnchorsYaml(const std::string& path, const std::vector<Anchor>& anchors,
                      const std::string& comment, std::string* error);

}  // namespace uwb_localizer
