// tag_servo's names for the landing board, whose one model is landing_geometry/board.h
// (tags, pad and tag frames, printed outline, the pad's top, the YAML schema), and the
// ViSP form of its tag frames that the pose estimator composes with.
#pragma once

#include <visp3/core/vpHomogeneousMatrix.h>

#include "landing_geometry/board.h"

namespace tag_servo {

using PadTag = landing_geometry::BoardTag;
using PadBoard = landing_geometry::Board;
using landing_geometry::loadBoard;
using landing_geometry::parseBoard;
using landing_geometry::printedScale;

// pMt: the tag's frame in the pad frame (PadBoard::tagToPad) as ViSP's matrix.
vpHomogeneousMatrix tagToPad(const PadBoard& board, const PadTag& tag);

}  // namespace tag_servo
