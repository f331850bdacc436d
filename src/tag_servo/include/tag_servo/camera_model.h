// tag_servo's name for the camera, whose one model is landing_geometry/camera.h (pinhole
// and distortion as sensor_msgs/CameraInfo gives them), and its ViSP form (toVisp).
#pragma once

#include "landing_geometry/camera.h"
#include "landing_geometry/visp.h"

namespace tag_servo {

using CameraModel = landing_geometry::PinholeCamera;
using landing_geometry::kMinFocalPx;

}  // namespace tag_servo
