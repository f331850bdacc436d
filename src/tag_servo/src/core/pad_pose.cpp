#include "tag_servo/pad_pose.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "tag_servo/frames.h"

namespace tag_servo {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

double polygonArea(const std::array<Eigen::Vector2d, 4>& c) {
  double a = 0.0;
  for (int i = 0; i < 4; ++i) {
    const auto& p = c[i];
    const auto& q = c[(i + 1) % 4];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return std::abs(a) / 2.0;
}

}  // namespace

vpHomogeneousMatrix refineLevelPose(const CameraModel& cam, const vpHomogeneousMatrix& cMp,
                                    const Eigen::Vector3d& up_cam,
                                    const std::vector<Eigen::Vector3d>& points,
                                    const std::vector<Eigen::Vector2d>& pixels) {
  const Eigen::Vector3d up = up_cam.normalized();
  const Eigen::Isometry3d T = toEigen(cMp);
  // Pad z onto up, keeping the heading; then Gauss-Newton on (t, yaw about up).
  const Eigen::Matrix3d R0 =
      Eigen::Quaterniond::FromTwoVectors(T.linear().col(2), up).toRotationMatrix() * T.linear();
  Eigen::Vector4d p(T.translation().x(), T.translation().y(), T.translation().z(), 0.0);
  const auto pose = [&](const Eigen::Vector4d& q) {
    Eigen::Isometry3d P = Eigen::Isometry3d::Identity();
    P.linear() = Eigen::AngleAxisd(q(3), up).toRotationMatrix() * R0;
    P.translation() = q.head<3>();
    return P;
  };
  const auto residuals = [&](const Eigen::Vector4d& q, Eigen::VectorXd* r) {
    const Eigen::Isometry3d P = pose(q);
    r->resize(2 * points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector3d c = P * points[i];
      if (!(c.z() > 1e-6)) return false;
      r->segment<2>(2 * i) = cam.project(c) - pixels[i];
    }
    return true;
  };
  Eigen::VectorXd r, r_step;
  if (!residuals(p, &r)) return cMp;
  for (int iteration = 0; iteration < 10; ++iteration) {
    Eigen::MatrixXd J(r.size(), 4);
    for (int k = 0; k < 4; ++k) {
      Eigen::Vector4d d = Eigen::Vector4d::Zero();
      d(k) = k < 3 ? 1e-6 * std::max(1.0, std::abs(p(2))) : 1e-6;
      Eigen::VectorXd rp, rm;
      if (!residuals(p + d, &rp) || !residuals(p - d, &rm)) return cMp;
      J.col(k) = (rp - rm) / (2.0 * d(k));
    }
    const Eigen::Vector4d step = (J.transpose() * J).ldlt().solve(-J.transpose() * r);
    if (!step.allFinite() || !residuals(p + step, &r_step)) break;
    p += step;
    r = r_step;
    if (step.head<3>().norm() < 1e-9 && std::abs(step(3)) < 1e-9) break;
  }
  return toVisp(pose(p));
}

std::string PoseConfig::invalidReason() const {
  if (!(flip_residual_ratio >= 1.0)) return "flip_residual_ratio must be >= 1";
  if (!(flip_residual_px >= 0.0)) return "flip_residual_px must be >= 0";
  if (!(max_tilt_deg > 0.0 && max_tilt_deg <= 90.0)) return "max_tilt_deg must be in (0, 90]";
  if (!(max_residual_px > 0.0)) return "max_residual_px must be > 0";
  if (!(pixel_noise_px > 0.0)) return "pixel_noise_px must be > 0";
  return "";
}

double padTilt(const vpHomogeneousMatrix& cMt, const Eigen::Vector3d& up_cam) {
  const Eigen::Vector3d normal = -toEigen(cMt).linear().col(2);  // tag z points into the pad
  return std::acos(std::clamp(normal.dot(up_cam.normalized()), -1.0, 1.0));
}

int chooseFlip(const std::vector<PoseCandidate>& candidates, const Eigen::Vector3d* up_cam,
               const PoseConfig& config, double* tilt_rad) {
  if (candidates.empty()) return -1;
  double best_residual = std::numeric_limits<double>::infinity();
  for (const auto& c : candidates) best_residual = std::min(best_residual, c.residual_px);
  const double plausible = best_residual * config.flip_residual_ratio + config.flip_residual_px;
  int chosen = -1;
  double chosen_tilt = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (candidates[i].residual_px > plausible) continue;
    if (up_cam == nullptr) {
      if (chosen < 0 || candidates[i].residual_px < candidates[chosen].residual_px) {
        chosen = static_cast<int>(i);
      }
      continue;
    }
    const double tilt = padTilt(candidates[i].cMt, *up_cam);
    if (tilt < chosen_tilt) {
      chosen = static_cast<int>(i);
      chosen_tilt = tilt;
    }
  }
  if (up_cam != nullptr && chosen >= 0 && chosen_tilt > config.max_tilt_deg * kDegToRad) {
    return -1;  // neither solution is a pad lying (nearly) flat: a wrong pose is worse than none
  }
  if (tilt_rad != nullptr) *tilt_rad = up_cam != nullptr ? chosen_tilt : std::nan("");
  return chosen;
}

PadPoseEstimator::PadPoseEstimator(const PadBoard& board, const PoseConfig& config)
    : board_(board), config_(config) {}

bool PadPoseEstimator::estimate(const std::vector<TagObservation>& observations,
                                const CameraModel& cam, const Eigen::Vector3d* up_cam,
                                PadMeasurement* out, std::string* why) const {
  std::vector<Eigen::Vector3d> points_pad;
  std::vector<Eigen::Vector2d> pixels;
  PadMeasurement m;
  double anchor_area = -1.0;
  vpHomogeneousMatrix c_m_p_init;
  double largest_size = 0.0;
  for (const auto& obs : observations) {
    const PadTag* tag = board_.find(obs.id);
    if (tag == nullptr || obs.candidates.empty()) continue;
    const int k = chooseFlip(obs.candidates, up_cam, config_);
    if (k < 0) continue;
    TagPose tp;
    tp.id = obs.id;
    tp.cMt = obs.candidates[k].cMt;
    tp.residual_px = obs.candidates[k].residual_px;
    for (std::size_t j = 0; j < obs.candidates.size(); ++j) {
      if (static_cast<int>(j) != k) tp.residual_alt_px = obs.candidates[j].residual_px;
    }
    const vpHomogeneousMatrix p_m_t = tagToPad(board_, *tag);
    // The tag covering most pixels gives the most accurate starting pose.
    const double area = polygonArea(obs.corners);
    if (area > anchor_area) {
      anchor_area = area;
      c_m_p_init = tp.cMt * p_m_t.inverse();
    }
    largest_size = std::max(largest_size, tag->size);
    const Eigen::Isometry3d T_p_t = toEigen(p_m_t);
    for (int c = 0; c < 4; ++c) {
      points_pad.push_back(T_p_t * obs.points_tag[c]);
      pixels.push_back(obs.corners[c]);
    }
    m.tags.push_back(tp);
  }
  if (m.tags.empty()) {
    *why = "no configured tag with an acceptable (level, consistent) pose";
    return false;
  }
  // Fusing all corners in one pose keeps the pad measurable while tags enter and
  // leave the view; with several tags the flip ambiguity also vanishes.
  m.cMp = m.tags.size() > 1 ? refinePose(cam, c_m_p_init, points_pad, pixels) : c_m_p_init;
  m.residual_px = reprojectionRms(cam, m.cMp, points_pad, pixels);
  if (!(m.residual_px <= config_.max_residual_px)) {
    *why = "fused pose residual " + std::to_string(m.residual_px) + " px exceeds max_residual_px";
    return false;
  }
  if (up_cam != nullptr) {
    // Pad frame z is up out of the pad.
    const Eigen::Vector3d normal = toEigen(m.cMp).linear().col(2);
    if (std::acos(std::clamp(normal.dot(up_cam->normalized()), -1.0, 1.0)) >
        config_.max_tilt_deg * kDegToRad) {
      *why = "fused pad pose is not level";
      return false;
    }
    if (config_.level_pad) {
      // A small far tag fixes its own tilt poorly (tens of degrees at 14 px) and the
      // error leaks into depth; the IMU knows it. Keep the level pose unless the
      // corners clearly disagree (the pad really is tilted).
      const vpHomogeneousMatrix level = refineLevelPose(cam, m.cMp, *up_cam, points_pad, pixels);
      const double level_residual = reprojectionRms(cam, level, points_pad, pixels);
      // The level pose is what goes out, so it must meet max_residual_px as the free one did.
      if (level_residual <=
              m.residual_px * config_.flip_residual_ratio + config_.flip_residual_px &&
          level_residual <= config_.max_residual_px) {
        m.cMp = level;
        m.residual_px = level_residual;
        for (auto& tp : m.tags) tp.cMt = level * tagToPad(board_, *board_.find(tp.id));
      }
    }
  }
  // Corner noise sigma (px) -> lateral sigma sigma*Z/f, depth sigma*Z^2/(f*S) (scale).
  const double z = m.cMp[2][3];
  const double f = 0.5 * (cam.fx + cam.fy);
  const double sigma = std::hypot(config_.pixel_noise_px, m.residual_px) /
                       std::sqrt(static_cast<double>(pixels.size()) / 4.0);
  const double lateral = sigma * z / f;
  const double depth = sigma * z * z / (f * largest_size);
  m.covariance_cam =
      Eigen::Vector3d(lateral * lateral, lateral * lateral, depth * depth).asDiagonal();
  // A turn about the normal moves the largest tag's corners, S / sqrt(2) from its centre,
  // by that radius times the angle: the heading's sigma is the lateral one over it.
  const double heading = lateral * std::sqrt(2.0) / largest_size;
  m.yaw_variance = heading * heading;
  *out = m;
  return true;
}

}  // namespace tag_servo
