#include "landing_common/ros/camera_info.h"

namespace landing_common {

std::string fromCameraInfo(const sensor_msgs::CameraInfo& info,
                           landing_geometry::PinholeCamera* camera) {
  landing_geometry::PinholeCamera c;
  if (!landing_geometry::distortionModelOf(info.distortion_model, &c.model) && !info.D.empty()) {
    return "unsupported distortion model '" + info.distortion_model + "'";
  }
  c.width = static_cast<int>(info.width);
  c.height = static_cast<int>(info.height);
  // A raw camera: K and D describe it (P is for rectified images).
  c.fx = info.K[0];
  c.fy = info.K[4];
  c.cx = info.K[2];
  c.cy = info.K[5];
  c.distortion = info.D;
  const std::string problem = c.invalidReason();
  if (problem.empty()) *camera = c;
  return problem;
}

sensor_msgs::CameraInfo toCameraInfo(const landing_geometry::PinholeCamera& camera) {
  sensor_msgs::CameraInfo info;
  info.width = static_cast<std::uint32_t>(camera.width);
  info.height = static_cast<std::uint32_t>(camera.height);
  const bool eight = camera.distortion.size() == 8;  // OpenCV reads 8 plumb_bob as rational
  info.distortion_model = camera.model == landing_geometry::DistortionModel::kPlumbBob && eight
                              ? "rational_polynomial"
                              : landing_geometry::distortionModelName(camera.model);
  info.D = camera.distortion;
  if (info.D.empty()) info.D.assign(5, 0.0);
  info.K = {camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {camera.fx, 0, camera.cx, 0, 0, camera.fy, camera.cy, 0, 0, 0, 1, 0};
  return info;
}

}  // namespace landing_common
