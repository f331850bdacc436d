// From which heights a downward camera sees the landing board: the geometry the
// landing state machine derives its search height, tracking height and blind final
// descent from (docs/architecture.md, "Derived thresholds"), instead of heights tuned
// for one camera and one tag.
#pragma once

#include "tag_servo/camera_model.h"
#include "tag_servo/pad_board.h"

namespace tag_servo {

struct BoardVisibility {
  // m above the pad: below it no tag's printed outline (white border included) is
  // sure to fit the image with the camera centred over the pad, whatever the pad's yaw
  // (the outline's circumscribed circle must fit inside the image's inscribed one).
  // A tag lost below this height is expected, not a failure.
  double fit_height = 0.0;
  // m above the pad: above it every tag's black square spans fewer than min_tag_px
  // pixels (at the smaller focal length), too few to be decoded.
  double detect_height = 0.0;
  // Half the narrower side of the image on the ground, per m of height (tan of half
  // the narrower field of view): a horizontal offset e moves the fit height up by
  // e / footprint_half_per_m.
  double footprint_half_per_m = 0.0;
};

// `camera` must be valid (CameraModel::valid()), `board` too (PadBoard::invalidReason),
// min_tag_px > 0. Distortion is ignored: it moves the image edge by a few pixels at most
// for the lenses tag_servo supports.
BoardVisibility boardVisibility(const PadBoard& board, const CameraModel& camera,
                                double min_tag_px);

}  // namespace tag_servo
