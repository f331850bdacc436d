// Reads the `~anchors` parameter, a map {ID: [x, y, z]} in metres, frame `uwb`.
#pragma once

#include <xmlrpcpp/XmlRpcValue.h>

#include <Eigen/Core>
#include <string>
#include <vector>

namespace uwb_localizer {

struct NamedAnchor {
  std::string id;
  Eigen::Vector3d position;
};

// Returns false with `error` naming the offending entry when the value is not a non-empty
// map of 3-element numeric, finite lists.
bool parseAnchors(XmlRpc::XmlRpcValue& value, std::vector<NamedAnchor>* anchors,
                  std::string* error);

}  // namespace uwb_localizer
