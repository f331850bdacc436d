// The landing board: tags of one family, of different sizes, at known offsets on the pad,
// so that some tag fits the view from 10 m down to touchdown. The one model of it: the
// simulator renders it, tag_servo detects it, scenario_params writes it for tag_servo.
//
// Frames: the pad frame has z up out of the pad surface, its origin at the pad's centre.
// Tags are axis-aligned with it: a tag image's rightward edge runs along pad +x, its upward
// edge along pad +y. A tag's own frame (ViSP / AprilTag: x right, y down, z into the tag)
// is therefore the pad frame rotated by 180 deg about x, moved to the tag's centre
// (tagToPad).
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace landing_geometry {

struct BoardTag {
  int id = 0;
  double size = 0.0;  // m, edge of the black square (what AprilTag's "size" measures)
  double x = 0.0;     // m, tag centre in the pad frame
  double y = 0.0;
};

// Printed edge (white border included) over the black-square edge for a family:
// total_width / width_at_border of the AprilTag library (tag36h11: 10 / 8 bits);
// 0 for a family it does not know.
double printedScale(const std::string& family);

struct Board {
  std::string family = "tag36h11";
  std::vector<BoardTag> tags;
  double pad_size = 0.0;  // m, edge of the pad itself (0 = just the tags' extent)

  // Empty when usable, else why not (no tags, duplicate ids, non-positive sizes...).
  std::string invalidReason() const;
  const BoardTag* find(int id) const;
  std::map<int, double> sizes() const;
  // pTt: the tag's frame in the pad frame.
  Eigen::Isometry3d tagToPad(const BoardTag& tag) const;
  // Corners (pad frame, z = 0) of every printed tag, white border included: what the
  // detector has to see.
  std::vector<Eigen::Vector3d> outline() const;
  // The four printed corners of one tag (pad frame, z = 0); an unknown family is taken
  // as tag36h11.
  std::vector<Eigen::Vector3d> outline(const BoardTag& tag) const;
  // m, radius of the circle about the pad's centre that lies on the pad: half pad_size,
  // or (pad_size 0) the circle inside the tags' bounding box (0 when the tags do not
  // surround the centre). A rangefinder beam meeting the surface inside it met the pad.
  double surfaceRadius() const;
};

// The board's one YAML schema (tag_servo's ~board_file, a scenario's `board:` block):
//   family: tag36h11          # optional, default tag36h11
//   pad_size: 0.6             # m, optional, default 0 (the tags' extent)
//   tags: [{id: 0, size: 0.38, x: 0.0, y: 0.0}, ...]   # x, y optional (0)
// Strict: an unknown key, a wrong type or a bad value throws std::runtime_error naming the
// key by its path below `where` ("board.tags[1].size: must be > 0"; "tags[1].size: ..."
// for where = ""). boardYaml writes a board so that parseBoard reads it back exactly (15
// significant digits).
Board readBoard(const YAML::Node& node, const std::string& where);
Board parseBoard(const std::string& yaml_text);
Board loadBoard(const std::string& path);
std::string boardYaml(const Board& board);

}  // namespace landing_geometry
