// One JSON line per detected tag, the format of tag_servo_detect (ARCHITECTURE.md).
#pragma once

#include <string>

#include "tag_servo/tag_detector.h"

namespace tag_servo {

// {"id": 0, "corners": [[u,v],...], "pose": {"t": [x,y,z], "q": [x,y,z,w]}, "residual": r}
// pose and residual only when `pose` is non-null (tag frame in the camera frame).
std::string detectionJson(const TagObservation& obs, const PoseCandidate* pose);

}  // namespace tag_servo
