#include "landing_geometry/camera.h"

#include <Eigen/LU>
#include <array>
#include <cmath>

namespace landing_geometry {
namespace {

// The eight coefficients k1 k2 p1 p2 k3 k4 k5 k6, missing ones zero.
std::array<double, 8> coefficients(const std::vector<double>& d) {
  std::array<double, 8> k{};
  for (std::size_t i = 0; i < d.size() && i < k.size(); ++i) k[i] = d[i];
  return k;
}

// OpenCV's model on normalised coordinates (x, y) = (X / Z, Y / Z):
// x_d = x radial + tangential, radial = (1 + k1 r2 + k2 r4 + k3 r6) / (1 + k4 r2 + k5 r4 + k6 r6).
double radial(const std::array<double, 8>& k, double r2) {
  return (1.0 + ((k[4] * r2 + k[1]) * r2 + k[0]) * r2) /
         (1.0 + ((k[7] * r2 + k[6]) * r2 + k[5]) * r2);
}

Eigen::Vector2d tangential(const std::array<double, 8>& k, const Eigen::Vector2d& p) {
  const double x = p.x(), y = p.y(), r2 = x * x + y * y;
  return {2.0 * k[2] * x * y + k[3] * (r2 + 2.0 * x * x),
          k[2] * (r2 + 2.0 * y * y) + 2.0 * k[3] * x * y};
}

// OpenCV's fisheye (equidistant) model: the ray at angle theta from the axis lands at
// theta_d = theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4 theta^8) from the centre.
Eigen::Vector2d distortEquidistant(const std::array<double, 8>& k, const Eigen::Vector2d& p) {
  const double r = p.norm();
  if (r < 1e-12) return p;
  const double theta = std::atan(r), t2 = theta * theta;
  const double theta_d = theta * (1.0 + t2 * (k[0] + t2 * (k[1] + t2 * (k[2] + t2 * k[3]))));
  return p * (theta_d / r);
}

Eigen::Vector2d distortNormalised(DistortionModel model, const std::array<double, 8>& k,
                                  const Eigen::Vector2d& p) {
  if (model == DistortionModel::kEquidistant) return distortEquidistant(k, p);
  return p * radial(k, p.squaredNorm()) + tangential(k, p);
}

}  // namespace

const char* distortionModelName(DistortionModel model) {
  switch (model) {
    case DistortionModel::kRationalPolynomial:
      return "rational_polynomial";
    case DistortionModel::kEquidistant:
      return "equidistant";
    case DistortionModel::kPlumbBob:
    default:
      return "plumb_bob";
  }
}

bool distortionModelOf(const std::string& name, DistortionModel* model) {
  for (DistortionModel m : {DistortionModel::kPlumbBob, DistortionModel::kRationalPolynomial,
                            DistortionModel::kEquidistant}) {
    if (name == distortionModelName(m)) {
      *model = m;
      return true;
    }
  }
  return false;
}

PinholeCamera PinholeCamera::fromFieldOfView(int width, int height, double hfov_deg) {
  PinholeCamera c;
  c.width = width;
  c.height = height;
  c.fx = c.fy = (width / 2.0) / std::tan(hfov_deg * M_PI / 360.0);
  c.cx = (width - 1) / 2.0;
  c.cy = (height - 1) / 2.0;
  return c;
}

std::string PinholeCamera::invalidReason() const {
  if (width <= 0 || height <= 0) return "image size is zero";
  for (double v : {fx, fy, cx, cy}) {
    if (!std::isfinite(v)) return "intrinsics are not finite";
  }
  // fuzz_detector: fx = 1e-300 passed a "> 0" check and ViSP threw.
  if (!(fx >= kMinFocalPx && fy >= kMinFocalPx)) return "focal length is below 1 px";
  for (double d : distortion) {
    if (!std::isfinite(d)) return "distortion coefficients are not finite";
  }
  const std::size_t n = distortion.size();
  const bool fits = n == 0 ||
                    (model == DistortionModel::kPlumbBob && (n == 4 || n == 5 || n == 8)) ||
                    (model == DistortionModel::kRationalPolynomial && n == 8) ||
                    (model == DistortionModel::kEquidistant && n == 4);
  if (!fits) {
    return "unsupported number of distortion coefficients (" + std::to_string(n) + " for " +
           distortionModelName(model) + ")";
  }
  return "";
}

bool PinholeCamera::hasDistortion() const {
  for (double d : distortion) {
    if (d != 0.0) return true;
  }
  return false;
}

Eigen::Vector2d PinholeCamera::project(const Eigen::Vector3d& p) const {
  return {cx + fx * p.x() / p.z(), cy + fy * p.y() / p.z()};
}

Eigen::Vector2d PinholeCamera::projectToImage(const Eigen::Vector3d& p) const {
  return distortPoint(project(p));
}

Eigen::Vector2d PinholeCamera::distortPoint(const Eigen::Vector2d& ideal) const {
  if (!hasDistortion()) return ideal;
  const Eigen::Vector2d n((ideal.x() - cx) / fx, (ideal.y() - cy) / fy);
  const Eigen::Vector2d d = distortNormalised(model, coefficients(distortion), n);
  return {cx + fx * d.x(), cy + fy * d.y()};
}

Eigen::Vector2d PinholeCamera::undistortPoint(const Eigen::Vector2d& raw) const {
  if (!hasDistortion()) return raw;
  const std::array<double, 8> k = coefficients(distortion);
  const Eigen::Vector2d target((raw.x() - cx) / fx, (raw.y() - cy) / fy);
  // Newton's method on distort(x) = target from x = target. OpenCV's fixed point
  // x = (target - tangential(x)) / radial(x) contracts by only ~0.8 per step near the
  // corners of a strong barrel lens (k1 -0.3, k2 0.1 at 90 deg); Newton converges
  // quadratically wherever the lens is monotonic (every calibrated one over its image).
  constexpr int kMaxSteps = 30;
  constexpr double kTolerance = 1e-12;  // normalised units: 1e-12 f px
  constexpr double kH = 1e-7;           // central-difference step of the Jacobian
  Eigen::Vector2d x = target;
  for (int i = 0; i < kMaxSteps; ++i) {
    Eigen::Matrix2d J;
    for (int c = 0; c < 2; ++c) {
      const Eigen::Vector2d h = Eigen::Vector2d::Unit(c) * kH;
      J.col(c) =
          (distortNormalised(model, k, x + h) - distortNormalised(model, k, x - h)) / (2.0 * kH);
    }
    const Eigen::Vector2d step = J.partialPivLu().solve(distortNormalised(model, k, x) - target);
    if (!step.allFinite()) break;  // a singular lens here: keep the last estimate
    x -= step;
    if (step.norm() < kTolerance) break;
  }
  return {cx + fx * x.x(), cy + fy * x.y()};
}

std::vector<Eigen::Vector2d> PinholeCamera::undistort(
    const std::vector<Eigen::Vector2d>& raw) const {
  if (!hasDistortion()) return raw;
  std::vector<Eigen::Vector2d> ideal;
  ideal.reserve(raw.size());
  for (const Eigen::Vector2d& p : raw) ideal.push_back(undistortPoint(p));
  return ideal;
}

}  // namespace landing_geometry
