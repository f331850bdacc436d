#include "landing_common/ros/param.h"

#include <cmath>

namespace landing_common {
namespace param {

Check<double> positive() {
  return [](const double& v) { return v > 0.0 && std::isfinite(v); };
}

Check<double> nonNegative() {
  return [](const double& v) { return v >= 0.0 && std::isfinite(v); };
}

Check<double> inRange(double lo, double hi) {
  return [lo, hi](const double& v) { return v >= lo && v <= hi; };
}

Check<std::string> nonEmpty() {
  return [](const std::string& s) { return !s.empty(); };
}

bool hasTypeOf(const XmlRpc::XmlRpcValue& v, const int*) {
  return v.getType() == XmlRpc::XmlRpcValue::TypeInt;
}

bool hasTypeOf(const XmlRpc::XmlRpcValue& v, const double*) {
  return v.getType() == XmlRpc::XmlRpcValue::TypeInt ||
         v.getType() == XmlRpc::XmlRpcValue::TypeDouble;
}

bool hasTypeOf(const XmlRpc::XmlRpcValue& v, const bool*) {
  return v.getType() == XmlRpc::XmlRpcValue::TypeBoolean;
}

bool hasTypeOf(const XmlRpc::XmlRpcValue& v, const std::string*) {
  return v.getType() == XmlRpc::XmlRpcValue::TypeString;
}

}  // namespace param
}  // namespace landing_common
