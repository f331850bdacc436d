#include "landing_geometry/board.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "landing_geometry/yaml_number.h"

namespace landing_geometry {

std::string yamlFloat(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.15g", v);
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string Board::invalidReason() const {
  if (tags.empty()) return "the board has no tags";
  std::set<int> ids;
  for (const auto& t : tags) {
    if (t.id < 0) return "tag id " + std::to_string(t.id) + " is negative";
    if (!ids.insert(t.id).second) return "tag id " + std::to_string(t.id) + " appears twice";
    if (!(t.size > 0.0) || !std::isfinite(t.size)) {
      return "tag " + std::to_string(t.id) + " has a non-positive size";
    }
    if (!std::isfinite(t.x) || !std::isfinite(t.y)) {
      return "tag " + std::to_string(t.id) + " has a non-finite offset";
    }
  }
  if (!(pad_size >= 0.0)) return "pad_size is negative";
  return "";
}

const BoardTag* Board::find(int id) const {
  for (const auto& t : tags) {
    if (t.id == id) return &t;
  }
  return nullptr;
}

std::map<int, double> Board::sizes() const {
  std::map<int, double> s;
  for (const auto& t : tags) s[t.id] = t.size;
  return s;
}

Eigen::Isometry3d Board::tagToPad(const BoardTag& tag) const {
  // Rotation by pi about x: tag x = pad x, tag y = -pad y, tag z = -pad z.
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  m.translation() = Eigen::Vector3d(tag.x, tag.y, 0.0);
  return m;
}

double printedScale(const std::string& family) {
  if (family == "tag36h11") return 10.0 / 8.0;
  if (family == "tag25h9") return 9.0 / 7.0;
  if (family == "tag16h5") return 8.0 / 6.0;
  if (family == "tagCircle21h7") return 9.0 / 5.0;
  if (family == "tagStandard41h12") return 9.0 / 5.0;
  return 0.0;
}

std::vector<Eigen::Vector3d> Board::outline(const BoardTag& t) const {
  // An unknown family (refused by the detector anyway) is taken as tag36h11.
  const double scale = printedScale(family) > 0.0 ? printedScale(family) : 1.25;
  const double half = t.size * scale / 2.0;
  std::vector<Eigen::Vector3d> corners;
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) corners.emplace_back(t.x + sx * half, t.y + sy * half, 0.0);
  }
  return corners;
}

std::vector<Eigen::Vector3d> Board::outline() const {
  std::vector<Eigen::Vector3d> corners;
  for (const auto& t : tags) {
    const std::vector<Eigen::Vector3d> c = outline(t);
    corners.insert(corners.end(), c.begin(), c.end());
  }
  return corners;
}

double Board::surfaceRadius() const {
  if (pad_size > 0.0) return pad_size / 2.0;
  const std::vector<Eigen::Vector3d> corners = outline();
  if (corners.empty()) return 0.0;
  double radius = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 2; ++axis) {
    double low = 0.0, high = 0.0;
    for (const auto& c : corners) {
      low = std::min(low, c[axis]);
      high = std::max(high, c[axis]);
    }
    radius = std::min({radius, -low, high});
  }
  return std::max(radius, 0.0);
}

namespace {

// "where.key" (just "key" at the top of a file).
std::string at(const std::string& where, const std::string& key) {
  return where.empty() ? key : where + "." + key;
}

[[noreturn]] void fail(const std::string& path, const std::string& rule) {
  throw std::runtime_error(path + ": " + rule);
}

// A map's keys must all be known: a misspelt key is named, never ignored.
void onlyKeys(const YAML::Node& map, const std::string& where, const std::set<std::string>& known) {
  if (!map.IsMap()) fail(where.empty() ? "the board" : where, "must be a map");
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    if (!known.count(key)) throw std::runtime_error(at(where, key) + ": unknown key");
  }
}

double number(const YAML::Node& map, const std::string& where, const char* key, double fallback) {
  const YAML::Node n = map[key];
  if (!n) return fallback;
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
    fail(at(where, key), "must be a finite number");
  }
  return v;
}

}  // namespace

Board readBoard(const YAML::Node& node, const std::string& where) {
  onlyKeys(node, where, {"family", "pad_size", "tags"});
  Board board;
  if (const YAML::Node f = node["family"]) {
    if (!f.IsScalar() || printedScale(f.Scalar()) <= 0.0) {
      fail(at(where, "family"),
           "must be one of tag36h11, tag25h9, tag16h5, tagCircle21h7, tagStandard41h12");
    }
    board.family = f.Scalar();
  }
  board.pad_size = number(node, where, "pad_size", 0.0);
  if (board.pad_size < 0.0) fail(at(where, "pad_size"), "must be >= 0");
  const YAML::Node tags = node["tags"];
  if (!tags || !tags.IsSequence() || tags.size() == 0) {
    fail(at(where, "tags"), "must be a non-empty list of {id, size, x, y}");
  }
  std::set<int> ids;
  for (std::size_t i = 0; i < tags.size(); ++i) {
    const std::string tag_at = at(where, "tags[" + std::to_string(i) + "]");
    onlyKeys(tags[i], tag_at, {"id", "size", "x", "y"});
    BoardTag t;
    const YAML::Node id = tags[i]["id"];
    if (!id || !id.IsScalar() || !YAML::convert<int>::decode(id, t.id) || t.id < 0) {
      fail(at(tag_at, "id"), "must be an integer >= 0");
    }
    if (!ids.insert(t.id).second) fail(at(tag_at, "id"), "duplicates another tag id");
    t.size = number(tags[i], tag_at, "size", 0.0);
    if (!(t.size > 0.0)) fail(at(tag_at, "size"), "must be > 0");
    t.x = number(tags[i], tag_at, "x", 0.0);
    t.y = number(tags[i], tag_at, "y", 0.0);
    board.tags.push_back(t);
  }
  return board;
}

Board parseBoard(const std::string& yaml_text) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(std::string("malformed board YAML: ") + e.what());
  }
  return readBoard(root, "");
}

Board loadBoard(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read board file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseBoard(ss.str());
}

std::string boardYaml(const Board& board) {
  std::ostringstream out;
  out << "family: " << board.family << "\n";
  out << "pad_size: " << yamlFloat(board.pad_size) << "\n";
  out << "tags:\n";
  for (const BoardTag& t : board.tags) {
    out << "- {id: " << t.id << ", size: " << yamlFloat(t.size) << ", x: " << yamlFloat(t.x)
        << ", y: " << yamlFloat(t.y) << "}\n";
  }
  return out.str();
}

}  // namespace landing_geometry
