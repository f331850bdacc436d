// Renders what a downward camera sees of the landing pad: a board of AprilTags
// (textures generated from the tag family, white border included) on a white pad,
// over a textured ground plane. ROS-free; used by the simulator's camera and by
// tag_servo's tests and benchmarks, so both see identical images.
#pragma once

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>

#include <memory>
#include <string>
#include <vector>

#include "landing_geometry/board.h"

namespace landing_sim {

// The board (landing_geometry/board.h: its tags, the pad frame and each tag's frame). The
// renderer draws the pad as a white square of edge pad_size (m, > 0) centred on the pad
// frame origin, carrying the tags.
using Board = landing_geometry::Board;
using BoardTag = landing_geometry::BoardTag;

// The scenario's default pad, the paper's: one tag36h11, id 0, 0.38 m, on a 0.6 m pad.
Board paperBoard();

// Grey levels of the rendered surfaces, kept off 0 and 255 so that sensor noise
// added afterwards is not clipped on the tag's black or white bits.
constexpr unsigned char kPadWhite = 230;
constexpr unsigned char kTagBlack = 25;
constexpr unsigned char kSkyGrey = 200;

class PadRenderer {
 public:
  // texture_px_per_m: resolution of the generated pad texture. Throws
  // std::invalid_argument naming the problem for an unknown family, an id outside
  // the family, a non-positive size, a tag (with its white border) reaching past
  // the pad's edge, overlapping another tag or repeating its id.
  explicit PadRenderer(const Board& board, double texture_px_per_m = 1500.0);
  ~PadRenderer();
  PadRenderer(const PadRenderer&) = delete;
  PadRenderer& operator=(const PadRenderer&) = delete;

  // cMp: pad frame expressed in the camera optical frame (ViSP convention cMo).
  // Fills `image` (already sized width x height) with ground texture and the pad.
  // Pixels are noise-free; add sensor noise separately.
  // The ground is the pad plane itself here (texture anchored to the pad frame).
  // Pixel (u, v) is the ray through the pixel centre u = j, v = i (ViSP's
  // convention); pixels whose ray misses every surface get the sky level.
  // Throws std::invalid_argument on a non-finite pose or non-positive px/py.
  void render(const vpCameraParameters& cam, const vpHomogeneousMatrix& cMp,
              vpImage<unsigned char>& image) const;

  // Same, with the ground given separately: cMg = ground frame (z up out of the
  // ground surface, the ground texture anchored to it, e.g. the world frame) in the
  // camera optical frame. A raised pad is a cMp above the ground plane; the nearer
  // surface along each ray wins.
  void render(const vpCameraParameters& cam, const vpHomogeneousMatrix& cMp,
              const vpHomogeneousMatrix& cMg, vpImage<unsigned char>& image) const;

  // Pose of tag i's frame (libapriltag's convention: origin at tag centre, x right,
  // y down in the tag image, z into the tag) in the pad frame. vpDetectorAprilTag
  // reports this frame after setZAlignedWithCameraAxis(true); by default it reports
  // it turned 180 deg about x (z out of the tag).
  vpHomogeneousMatrix tagToPad(std::size_t i) const;

  const Board& board() const;

  // The generated pad texture at full resolution (row 0 = the pad's +y edge,
  // column 0 = its -x edge), e.g. to print it or to feed vpImageSimulator.
  vpImage<unsigned char> padTexture() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace landing_sim
