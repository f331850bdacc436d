#include "tag_servo/roi_predictor.h"

#include <algorithm>
#include <cmath>

#include "tag_servo/frames.h"

namespace tag_servo {

std::string RoiConfig::invalidReason() const {
  if (!(margin >= 0.0)) return "roi margin must be >= 0";
  if (margin_px < 0) return "roi margin_px must be >= 0";
  if (!(max_age_s > 0.0)) return "roi max_age_s must be > 0";
  if (!(full_resolution_below_px >= 0.0)) return "roi full_resolution_below_px must be >= 0";
  if (!(max_area_fraction > 0.0 && max_area_fraction <= 1.0)) {
    return "roi max_area_fraction must be in (0, 1]";
  }
  return "";
}

void RoiPredictor::update(double stamp, const vpHomogeneousMatrix& cMp) {
  if (count_ > 0 && !(stamp > stamp_[0])) {
    count_ = 0;  // time went backwards: restart the history
  }
  stamp_[1] = stamp_[0];
  pose_[1] = pose_[0];
  stamp_[0] = stamp;
  pose_[0] = cMp;
  count_ = std::min(count_ + 1, 2);
}

Roi RoiPredictor::predict(double stamp, const CameraModel& cam,
                          const std::vector<Eigen::Vector3d>& outline,
                          double* predicted_depth) const {
  if (count_ == 0 || !cam.valid()) return Roi();
  const double age = stamp - stamp_[0];
  if (!(age >= 0.0) || age > config_.max_age_s) return Roi();
  Eigen::Isometry3d T = toEigen(pose_[0]);
  if (count_ == 2 && stamp_[0] - stamp_[1] <= config_.max_age_s) {
    // Constant velocity of the pad origin in the camera frame; rotation is held.
    const Eigen::Vector3d v =
        (T.translation() - toEigen(pose_[1]).translation()) / (stamp_[0] - stamp_[1]);
    T.translation() += v * age;
  }
  double u0 = 1e18, v0 = 1e18, u1 = -1e18, v1 = -1e18;
  if (outline.empty()) return Roi();
  for (const Eigen::Vector3d& corner : outline) {
    const Eigen::Vector3d p = T * corner;
    if (!(p.z() > 0.05)) return Roi();                 // board reaches behind the camera
    const Eigen::Vector2d px = cam.projectToImage(p);  // the ROI is of the raw image
    u0 = std::min(u0, px.x());
    v0 = std::min(v0, px.y());
    u1 = std::max(u1, px.x());
    v1 = std::max(v1, px.y());
  }
  const double mu = (u1 - u0) * config_.margin + config_.margin_px;
  const double mv = (v1 - v0) * config_.margin + config_.margin_px;
  const int x0 = std::max(0, static_cast<int>(std::floor(u0 - mu)));
  const int y0 = std::max(0, static_cast<int>(std::floor(v0 - mv)));
  const int x1 = std::min(cam.width, static_cast<int>(std::ceil(u1 + mu)));
  const int y1 = std::min(cam.height, static_cast<int>(std::ceil(v1 + mv)));
  if (x1 - x0 < 8 || y1 - y0 < 8) return Roi();  // predicted out of view: search everything
  const double area = static_cast<double>(x1 - x0) * (y1 - y0);
  if (area > config_.max_area_fraction * cam.width * cam.height) return Roi();
  if (predicted_depth != nullptr) *predicted_depth = T.translation().z();
  return Roi{x0, y0, x1 - x0, y1 - y0};
}

}  // namespace tag_servo
