#include "tools/yaml_param_value.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace uwb_localizer {

namespace {

ParamValue scalar(const YAML::Node& node) {
  ParamValue v;
  v.type = ParamValue::Type::kString;
  v.text = node.Scalar();
  if (node.Tag() == "!") return v;  // quoted: a string whatever it reads
  const std::string& s = v.text;
  if (s == "true" || s == "True" || s == "TRUE" || s == "false" || s == "False" || s == "FALSE") {
    v.type = ParamValue::Type::kBool;
    v.boolean = s[0] == 't' || s[0] == 'T';
    return v;
  }
  char* end = nullptr;
  const long integer = std::strtol(s.c_str(), &end, 10);
  if (!s.empty() && end && *end == '\0') {
    v.type = ParamValue::Type::kInt;
    v.integer = integer;
    return v;
  }
  if (s == ".nan" || s == ".NaN" || s == ".NAN") {
    v.type = ParamValue::Type::kDouble;
    v.real = std::numeric_limits<double>::quiet_NaN();
    return v;
  }
  if (s == ".inf" || s == "+.inf" || s == "-.inf" || s == ".Inf" || s == "-.Inf") {
    v.type = ParamValue::Type::kDouble;
    v.real = (s[0] == '-' ? -1.0 : 1.0) * std::numeric_limits<double>::infinity();
    return v;
  }
  const double real = std::strtod(s.c_str(), &end);
  if (!s.empty() && end && *end == '\0') {
    v.type = ParamValue::Type::kDouble;
    v.real = real;
  }
  return v;
}

ParamValue convert(const YAML::Node& node) {
  ParamValue v;
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return scalar(node);
    case YAML::NodeType::Sequence:
      v.type = ParamValue::Type::kList;
      for (const auto& item : node) v.list.push_back(convert(item));
      break;
    case YAML::NodeType::Map:
      v.type = ParamValue::Type::kMap;
      for (const auto& entry : node) v.map[entry.first.as<std::string>()] = convert(entry.second);
      break;
    default:
      break;  // null, undefined: kNone
  }
  return v;
}

}  // namespace

bool loadYaml(const std::string& path, ParamValue* value, std::string* error) {
  try {
    *value = convert(YAML::LoadFile(path));
  } catch (const std::exception& e) {
    *error = path + ": " + e.what();
    return false;
  }
  return true;
}

bool writeAnchorsYaml(const std::string& path, const std::vector<Anchor>& anchors,
                      const std::string& comment, std::string* error) {
  std::ostringstream s;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) s << "# " << line << "\n";
  s << "anchors:\n" << std::setprecision(6) << std::fixed;
  for (const auto& a : anchors) {
    std::string id = a.id;  // single-quoted YAML: a quote is written twice
    for (size_t at = id.find('\''); at != std::string::npos; at = id.find('\'', at + 2)) {
      id.insert(at, "'");
    }
    s << "  '" << id << "': {position: [" << a.position.x() << ", " << a.position.y() << ", "
      << a.position.z() << "], bias: " << std::setprecision(4) << a.bias << std::setprecision(6)
      << "}\n";
  }
  std::ofstream out(path);
  out << s.str();
  if (!out) {
    *error = "cannot write " + path;
    return false;
  }
  return true;
}

}  // namespace uwb_localizer
