#include "landing_common/ros/param.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>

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

namespace {
thread_local Recording* current = nullptr;

// The entry's default and the documented value agree (YAML's own reading of the text).
bool sameValue(const XmlRpc::XmlRpcValue& code, const YAML::Node& doc) {
  XmlRpc::XmlRpcValue v = code;  // XmlRpcValue's conversions are not const
  try {
    switch (v.getType()) {
      case XmlRpc::XmlRpcValue::TypeInt:
        return doc.as<int>() == static_cast<int>(v);
      case XmlRpc::XmlRpcValue::TypeDouble: {
        const double d = static_cast<double>(v), y = doc.as<double>();
        return d == y || (std::isnan(d) && std::isnan(y)) ||
               std::abs(d - y) <= 1e-12 * std::max(std::abs(d), std::abs(y));
      }
      case XmlRpc::XmlRpcValue::TypeBoolean:
        return doc.as<bool>() == static_cast<bool>(v);
      case XmlRpc::XmlRpcValue::TypeString:
        return doc.IsNull() ? static_cast<std::string>(v).empty()
                            : doc.as<std::string>() == static_cast<std::string>(v);
      default:
        return false;
    }
  } catch (const YAML::Exception&) {
    return false;
  }
}

}  // namespace

Recording::Recording() : previous_(current) { current = this; }
Recording::~Recording() { current = previous_; }
Recording* Recording::active() { return current; }

void Recording::add(const std::string& name, const XmlRpc::XmlRpcValue& value,
                    const std::string& requirement) {
  entries_.push_back(TableEntry{name, value, requirement});
}

std::string documentationProblems(const std::vector<TableEntry>& entries,
                                  const std::string& yaml_text) {
  const YAML::Node doc = YAML::Load(yaml_text);
  std::ostringstream problems;
  for (const TableEntry& e : entries) {
    const YAML::Node n = doc[e.name];
    XmlRpc::XmlRpcValue v = e.default_value;
    if (!n) {
      problems << e.name << ": not documented (default " << v.toXml() << ")\n";
    } else if (!sameValue(e.default_value, n)) {
      problems << e.name << ": documented as " << YAML::Dump(n) << ", the code's default is "
               << v.toXml() << "\n";
    }
  }
  return problems.str();
}

std::string documentationProblemsInFile(const std::vector<TableEntry>& entries,
                                        const std::string& yaml_path) {
  std::ifstream in(yaml_path);
  if (!in) return "cannot read " + yaml_path + "\n";
  std::stringstream text;
  text << in.rdbuf();
  return documentationProblems(entries, text.str());
}

}  // namespace param
}  // namespace landing_common
