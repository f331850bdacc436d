// sensor_msgs/CameraInfo <-> the stack's one camera model (landing_geometry/camera.h), once:
// tag_servo reads the camera it is given, the simulator publishes the camera it renders
// with.
#pragma once

#include <sensor_msgs/CameraInfo.h>

#include <string>

#include "landing_geometry/camera.h"

namespace landing_common {

// The camera of a raw (unrectified) camera_info: size, K and D. Empty when `info`
// describes a usable camera (written to *camera), else why not: a distortion model other
// than plumb_bob / rational_polynomial / equidistant (with coefficients), or
// PinholeCamera::invalidReason(). *camera is written only on success.
std::string fromCameraInfo(const sensor_msgs::CameraInfo& info,
                           landing_geometry::PinholeCamera* camera);

// The camera_info of `camera` (header left empty): its model and D (plumb_bob with 8
// coefficients is named rational_polynomial; no coefficients: five zeros), K, R the
// identity, P = [K | 0].
sensor_msgs::CameraInfo toCameraInfo(const landing_geometry::PinholeCamera& camera);

}  // namespace landing_common
