#include "landing_sim/stack_params.h"

#include <cstdint>
#include <sstream>
#include <stdexcept>

#include "landing_geometry/board.h"
#include "landing_geometry/yaml_number.h"

namespace landing_sim {
using landing_geometry::yamlFloat;

std::string stackParamYaml(const Scenario& scenario, const std::string& key) {
  std::ostringstream out;
  if (key == "anchors") {
    out << "{";
    for (std::size_t i = 0; i < scenario.uwb.anchors.size(); ++i) {
      const Eigen::Vector3d& a = scenario.uwb.anchors[i];
      out << (i ? ", " : "") << anchorId(i) << ": [" << yamlFloat(a.x()) << ", " << yamlFloat(a.y())
          << ", " << yamlFloat(a.z()) << "]";
    }
    out << "}";
  } else if (key == "tag_family") {
    out << scenario.tag.family;
  } else if (key == "tag_id") {
    out << scenario.tag.id;
  } else if (key == "tag_size") {
    out << yamlFloat(scenario.tag.size);
  } else if (key == "pad_height") {
    out << yamlFloat(scenario.platform.height);
  } else if (key == "seed") {
    out << scenario.seed;
  } else if (key == "duration_s") {
    out << yamlFloat(scenario.duration_s);
  } else {
    throw std::invalid_argument("unknown key '" + key +
                                "' (anchors, tag_family, tag_id, tag_size, pad_height, seed, "
                                "duration_s, board_file, check)");
  }
  return out.str() + "\n";
}

std::string boardYaml(const Scenario& scenario) {
  return landing_geometry::boardYaml(scenario.board);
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
