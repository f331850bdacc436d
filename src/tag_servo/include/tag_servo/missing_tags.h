// The board cross-checks its own detections: a pose that puts a plainly decodable tag
// of the board wholly inside the searched image, where the detector found nothing, is
// not the pad. Small-alphabet families (tag16h5 above all) decode a few false tags per
// second in image noise or texture; a false one among the board's small tags, far from
// the pad, otherwise starts a target the UWB cross-check rejects a moment later, and
// every such start costs the landing a retry.
#pragma once

#include <visp3/core/vpHomogeneousMatrix.h>

#include <set>
#include <string>

#include "tag_servo/camera_model.h"
#include "tag_servo/pad_board.h"
#include "tag_servo/tag_detector.h"

namespace tag_servo {

struct MissingTagConfig {
  // px: the black-square edge from which the detector is sure to decode a tag (the
  // same bound BoardVisibility uses for the heights).
  double min_tag_px = 16.0;
  // A missing tag contradicts the pose only when its edge is at least this many times
  // the largest found tag's (a tag twice the size has four times the pixels per bit):
  // glare or a shadow on one tag is not taken for a false detection. 0 = no check.
  double ratio = 2.0;
  std::string invalidReason() const;
};

// Empty when the pose is consistent with what was found, else why not (the first
// contradicting tag, its projected edge and the largest found one's). cMp: the fused
// pad pose; found: the board's ids the detector found (in the pose or not); searched:
// the region the detector searched (Roi::fullFrame() = the whole image of `cam`).
std::string missingTagContradiction(const PadBoard& board, const vpHomogeneousMatrix& cMp,
                                    const std::set<int>& found, const CameraModel& cam,
                                    const Roi& searched, const MissingTagConfig& config);

}  // namespace tag_servo
