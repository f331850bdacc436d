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

namespace landing_geometry {

namespace {

// A YAML double scalar that reads back as written: 15 significant digits, and always a
// decimal point or exponent, so that 1.0 stays a float where the reader's type depends on
// it.
std::string floating(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.15g", v);
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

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

Board parseBoard(const std::string& yaml_text) {
  Board board;
  try {
    const YAML::Node root = YAML::Load(yaml_text);
    if (root["family"]) board.family = root["family"].as<std::string>();
    if (root["pad_size"]) board.pad_size = root["pad_size"].as<double>();
    const YAML::Node tags = root["tags"];
    if (!tags || !tags.IsSequence()) throw std::runtime_error("'tags' must be a list");
    for (const auto& node : tags) {
      BoardTag t;
      t.id = node["id"].as<int>();
      t.size = node["size"].as<double>();
      t.x = node["x"] ? node["x"].as<double>() : 0.0;
      t.y = node["y"] ? node["y"].as<double>() : 0.0;
      board.tags.push_back(t);
    }
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(std::string("malformed board YAML: ") + e.what());
  }
  const std::string why = board.invalidReason();
  if (!why.empty()) throw std::runtime_error("invalid board: " + why);
  return board;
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
  out << "pad_size: " << floating(board.pad_size) << "\n";
  out << "tags:\n";
  for (const BoardTag& t : board.tags) {
    out << "- {id: " << t.id << ", size: " << floating(t.size) << ", x: " << floating(t.x)
        << ", y: " << floating(t.y) << "}\n";
  }
  return out.str();
}

}  // namespace landing_geometry
