// The landing board: several tags of one family, of different sizes, at known
// offsets on the pad, so that some tag fits the view from 10 m down to touchdown.
// Frames follow landing_sim/pad_renderer.h: pad frame z up out of the pad; each
// tag's frame (ViSP/AprilTag: x right, y down, z into the tag) is the pad frame
// rotated by 180 deg about x, translated to the tag centre.
#pragma once

#include <visp3/core/vpHomogeneousMatrix.h>

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace tag_servo {

struct PadTag {
  int id = 0;
  double size = 0.0;  // m, edge of the black square
  double x = 0.0;     // m, tag centre in the pad frame
  double y = 0.0;
};

// Printed edge (white border included) over the black-square edge for a family:
// total_width / width_at_border of the AprilTag library (tag36h11: 10 / 8 bits);
// 0 for an unknown family.
double printedScale(const std::string& family);

struct PadBoard {
  std::string family = "tag36h11";
  std::vector<PadTag> tags;
  double pad_size = 0.0;  // m, edge of the pad itself (0 = just the tags' extent)

  // Empty when usable, else why not (no tags, duplicate ids, non-positive sizes...).
  std::string invalidReason() const;
  const PadTag* find(int id) const;
  std::map<int, double> sizes() const;
  // pMt: tag frame in the pad frame.
  vpHomogeneousMatrix tagToPad(const PadTag& tag) const;
  // Corners (pad frame, z = 0) of every printed tag, white border included: what
  // the detector has to see.
  std::vector<Eigen::Vector3d> outline() const;
  // The four printed corners of one tag (pad frame, z = 0).
  std::vector<Eigen::Vector3d> outline(const PadTag& tag) const;
  // m, radius of the circle about the pad's centre that lies on the pad: half pad_size,
  // or (pad_size 0) the circle inside the tags' bounding box (0 when the tags do not
  // surround the centre). A rangefinder beam meeting the surface inside it met the pad.
  double surfaceRadius() const;
};

// Parses a board from YAML text:
//   family: tag36h11
//   pad_size: 0.6
//   tags: [{id: 0, size: 0.38, x: 0.0, y: 0.0}, ...]
// Throws std::runtime_error with a readable message on malformed or invalid input.
PadBoard parsePadBoard(const std::string& yaml_text);
PadBoard loadPadBoard(const std::string& path);

}  // namespace tag_servo
