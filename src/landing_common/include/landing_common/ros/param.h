// Reading a node's private parameters strictly, the one way every package of the stack
// does it: a value of the wrong type or out of its range refuses the start-up with a
// message that starts with "~<key>", never silently the default. roscpp's own conversions
// are too lenient for a flight configuration: getParam() rounds 1.5 to an int, and param()
// keeps the default for a value of the wrong type (`tag_size: "0.5 m"` must not fly 0.38 m).
//
// Each package keeps its table of parameters in one function that reads them all (name,
// default in the struct it fills, rule and unit in the call, documentation in its
// config/<pkg>.yaml); this header is the only reader.
#pragma once

#include <ros/node_handle.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>

namespace landing_common {
namespace param {

template <typename T>
using Check = std::function<bool(const T&)>;

Check<double> positive();                     // > 0 and finite
Check<double> nonNegative();                  // >= 0 and finite
Check<double> inRange(double lo, double hi);  // in [lo, hi]; false for NaN
Check<std::string> nonEmpty();                // e.g. a frame name
template <typename T>
Check<T> any() {
  return [](const T&) { return true; };
}

// Whether a parameter server value has the type of T: an int where a double is expected
// is a double; a double where an int is expected, or a string for a number, is not.
bool hasTypeOf(const XmlRpc::XmlRpcValue& v, const int*);
bool hasTypeOf(const XmlRpc::XmlRpcValue& v, const double*);
bool hasTypeOf(const XmlRpc::XmlRpcValue& v, const bool*);
bool hasTypeOf(const XmlRpc::XmlRpcValue& v, const std::string*);

// Reads ~name into *value when it is set (else *value keeps its default, the documented
// one). Throws std::invalid_argument naming the key for a value of the wrong type, or
// one (set or default) failing `ok`; `requirement` says the rule and unit in the message,
// e.g. "must be > 0 (s)".
template <typename T>
void read(const ros::NodeHandle& pnh, const std::string& name, T* value,
          const Check<T>& ok = any<T>(), const std::string& requirement = "") {
  XmlRpc::XmlRpcValue raw;
  if (pnh.getParam(name, raw) && (!hasTypeOf(raw, value) || !pnh.getParam(name, *value))) {
    throw std::invalid_argument("~" + name + " has the wrong type" +
                                (requirement.empty() ? "" : " (" + requirement + ")"));
  }
  if (!ok(*value)) {
    std::ostringstream s;
    s << "~" << name << " = " << *value << " " << requirement;
    throw std::invalid_argument(s.str());
  }
}

}  // namespace param
}  // namespace landing_common
