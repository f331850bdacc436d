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
#include <vector>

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

// A package's parameter table as its loader has it: every key read() was asked for, with
// its default (the value before the server's) and its rule. Filled while a Recording is
// alive on this thread; tests compare it with the config file that documents the package
// (documentationProblems).
struct TableEntry {
  std::string name;
  XmlRpc::XmlRpcValue default_value;
  std::string requirement;
};

class Recording {
 public:
  Recording();
  ~Recording();
  Recording(const Recording&) = delete;
  Recording& operator=(const Recording&) = delete;
  const std::vector<TableEntry>& entries() const { return entries_; }
  // The recording alive on this thread, or nullptr.
  static Recording* active();
  void add(const std::string& name, const XmlRpc::XmlRpcValue& value,
           const std::string& requirement);

 private:
  std::vector<TableEntry> entries_;
  Recording* previous_;
};

// "" when `yaml_text` (a package's config/<pkg>.yaml) has a top-level key for every entry
// with the entry's default (numbers compared as doubles), else one line per key that is
// missing or documented with another default.
std::string documentationProblems(const std::vector<TableEntry>& entries,
                                  const std::string& yaml_text);
// The same for the file at `yaml_path` (an unreadable file is a problem too).
std::string documentationProblemsInFile(const std::vector<TableEntry>& entries,
                                        const std::string& yaml_path);

// Reads ~name into *value when it is set (else *value keeps its default, the documented
// one). Throws std::invalid_argument naming the key for a value of the wrong type, or
// one (set or default) failing `ok`; `requirement` says the rule and unit in the message,
// e.g. "must be > 0 (s)".
template <typename T>
void read(const ros::NodeHandle& pnh, const std::string& name, T* value,
          const Check<T>& ok = any<T>(), const std::string& requirement = "") {
  if (Recording* r = Recording::active()) r->add(name, XmlRpc::XmlRpcValue(*value), requirement);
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
