#include "landing_sim/stack_params.h"

#include <cstdint>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "landing_geometry/board.h"
#include "landing_sim/camera_sensor.h"

namespace landing_sim {
namespace {

// 15 significant digits: a scenario's decimal values read back as written.
std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.15g", v);
  return buf;
}

// A YAML double scalar: always with a decimal point or exponent, so that 1.0 stays a
// float where the reader's type depends on it.
std::string floating(double v) {
  std::string s = number(v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

std::string stackParamYaml(const Scenario& scenario, const std::string& key) {
  std::ostringstream out;
  if (key == "anchors") {
    out << "{";
    for (std::size_t i = 0; i < scenario.uwb.anchors.size(); ++i) {
      const Eigen::Vector3d& a = scenario.uwb.anchors[i];
      out << (i ? ", " : "") << anchorId(i) << ": [" << floating(a.x()) << ", " << floating(a.y())
          << ", " << floating(a.z()) << "]";
    }
    out << "}";
  } else if (key == "tag_family") {
    out << scenario.tag.family;
  } else if (key == "tag_id") {
    out << scenario.tag.id;
  } else if (key == "tag_size") {
    out << floating(scenario.tag.size);
  } else if (key == "pad_height") {
    out << floating(scenario.platform.height);
  } else if (key == "seed") {
    out << scenario.seed;
  } else if (key == "duration_s") {
    out << floating(scenario.duration_s);
  } else {
    throw std::invalid_argument("unknown key '" + key +
                                "' (anchors, tag_family, tag_id, tag_size, pad_height, seed, "
                                "duration_s, board_file, check)");
  }
  return out.str() + "\n";
}

std::string boardYaml(const Scenario& scenario) {
  return landing_geometry::boardYaml(boardFromScenario(scenario));
}

std::string contentDigest(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a, 64 bit
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace landing_sim
