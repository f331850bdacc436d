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

const char* typeName(const XmlRpc::XmlRpcValue& v) {
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return "a bool";
    case XmlRpc::XmlRpcValue::TypeInt:
      return "an int";
    case XmlRpc::XmlRpcValue::TypeDouble:
      return "a double";
    case XmlRpc::XmlRpcValue::TypeString:
      return "a string";
    case XmlRpc::XmlRpcValue::TypeArray:
      return "a list";
    case XmlRpc::XmlRpcValue::TypeStruct:
      return "a map";
    default:
      return "another type";
  }
}

}  // namespace

bool parseAnchors(XmlRpc::XmlRpcValue& value, std::vector<NamedAnchor>* anchors,
                  std::string* error) {
  anchors->clear();
  if (value.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
    *error = std::string("must be a map {ID: [x, y, z], ...}, got ") + typeName(value);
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
      s << "entry '" << anchor.id << "' must be a list of 3 finite numbers [x, y, z] (m), got "
        << typeName(xyz);
      if (xyz.getType() == XmlRpc::XmlRpcValue::TypeArray) s << " of " << xyz.size();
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
