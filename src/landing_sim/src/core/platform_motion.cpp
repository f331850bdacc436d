#include "landing_sim/platform_motion.h"

#include <cmath>

namespace landing_sim {

Eigen::Isometry3d PadState::worldFromPad() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(position);
  t.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return t;
}

Eigen::Vector3d PadState::toPad(const Eigen::Vector3d& world_point) const {
  return worldFromPad().inverse() * world_point;
}

PlatformMotion::PlatformMotion(const PlatformConfig& config) : config_(config) {}

PadState PlatformMotion::at(double t) const {
  const double h = config_.heading_deg * M_PI / 180.0;
  const Eigen::Vector2d dir(std::cos(h), std::sin(h));
  const Eigen::Vector2d left(-dir.y(), dir.x());
  Eigen::Vector2d p = config_.start, v = Eigen::Vector2d::Zero();
  PadState s;
  s.yaw = h;
  switch (config_.motion) {
    case PlatformMotionKind::kStatic:
      break;
    case PlatformMotionKind::kLine:
      p += config_.speed * t * dir;
      v = config_.speed * dir;
      break;
    case PlatformMotionKind::kCircle: {
      // Counter-clockwise, starting at `start` heading along `heading_deg`.
      const double w = config_.speed / config_.radius;
      const Eigen::Vector2d centre = config_.start + config_.radius * left;
      const double theta = h - M_PI / 2.0 + w * t;
      p = centre + config_.radius * Eigen::Vector2d(std::cos(theta), std::sin(theta));
      v = config_.speed * Eigen::Vector2d(-std::sin(theta), std::cos(theta));
      s.yaw = std::remainder(h + w * t, 2.0 * M_PI);
      s.yaw_rate = w;
      break;
    }
    case PlatformMotionKind::kSine: {
      const double w = 2.0 * M_PI / config_.period_s;
      p += config_.speed * t * dir + config_.amplitude * std::sin(w * t) * left;
      v = config_.speed * dir + config_.amplitude * w * std::cos(w * t) * left;
      break;
    }
  }
  s.position = Eigen::Vector3d(p.x(), p.y(), config_.height);
  s.velocity = Eigen::Vector3d(v.x(), v.y(), 0.0);
  return s;
}

}  // namespace landing_sim
