#include "ros/anchor_parameter.h"

#include <cmath>
#include <sstream>

namespace uwb_localizer {

namespace {

bool toDouble(XmlRpc::XmlRpcValue& v, double* out) {
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
    *out = static_cast<double>(v);
  } else if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) {
    *out = static_cast<int>(v);
  } else {
    return false;
  }
  return std::isfinite(*out);
}

}  // namespace

bool parseAnchors(XmlRpc::XmlRpcValue& value, std::vector<NamedAnchor>* anchors,
                  std::string* error) {
  anchors->clear();
  if (value.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
    *error = "must be a map {ID: [x, y, z], ...}";
    return false;
  }
  for (auto it = value.begin(); it != value.end(); ++it) {
    XmlRpc::XmlRpcValue& xyz = it->second;
    NamedAnchor anchor;
    anchor.id = it->first;
    bool ok = xyz.getType() == XmlRpc::XmlRpcValue::TypeArray && xyz.size() == 3;
    for (int k = 0; ok && k < 3; ++k) ok = toDouble(xyz[k], &anchor.position[k]);
    if (!ok) {
      std::ostringstream s;
      s << "entry '" << anchor.id << "' must be a list of 3 finite numbers [x, y, z] (m)";
      *error = s.str();
      return false;
    }
    anchors->push_back(anchor);
  }
  if (anchors->empty()) {
    *error = "is an empty map";
    return false;
  }
  return true;
}

}  // namespace uwb_localizer
