#include "landing_sim/camera_model.h"

#include <visp3/core/vpRzyxVector.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace landing_sim {
namespace {

template <typename T>
std::string bad(const char* key, const char* rule, const T& value) {
  std::ostringstream msg;
  msg << "camera." << key << " must be " << rule << ", got " << value;
  return msg.str();
}

}  // namespace

std::string validateCameraConfig(const CameraConfig& c) {
  if (c.width < 2 || c.width > 8192) return bad("width", "in [2, 8192]", c.width);
  if (c.height < 2 || c.height > 8192) return bad("height", "in [2, 8192]", c.height);
  if (!(c.hfov_deg > 0.0 && c.hfov_deg < 180.0)) return bad("hfov_deg", "in (0, 180)", c.hfov_deg);
  if (!(c.rate_hz > 0.0 && std::isfinite(c.rate_hz))) return bad("rate_hz", "> 0", c.rate_hz);
  if (!(c.latency_s >= 0.0 && std::isfinite(c.latency_s)))
    return bad("latency_s", ">= 0", c.latency_s);
  if (!(c.noise_std >= 0.0 && std::isfinite(c.noise_std)))
    return bad("noise_std", ">= 0", c.noise_std);
  for (double a : c.mount_rpy_deg)
    if (!std::isfinite(a)) return bad("mount_rpy_deg", "finite", a);
  for (double x : c.mount_xyz_m)
    if (!std::isfinite(x)) return bad("mount_xyz_m", "finite", x);
  return {};
}

CameraModel::CameraModel(const CameraConfig& config) : config_(config) {
  const std::string error = validateCameraConfig(config);
  if (!error.empty()) throw std::invalid_argument(error);
  const double f = (config.width / 2.0) / std::tan(config.hfov_deg * M_PI / 360.0);
  intrinsics_.initPersProjWithoutDistortion(f, f, (config.width - 1) / 2.0,
                                            (config.height - 1) / 2.0);
}

vpHomogeneousMatrix CameraModel::baseToCameraLink() const {
  const double k = M_PI / 180.0;
  // vpRzyxVector(phi, theta, psi) is R = Rz(phi) Ry(theta) Rx(psi).
  const vpRotationMatrix R(vpRzyxVector(config_.mount_rpy_deg[2] * k, config_.mount_rpy_deg[1] * k,
                                        config_.mount_rpy_deg[0] * k));
  const vpTranslationVector t(config_.mount_xyz_m[0], config_.mount_xyz_m[1],
                              config_.mount_xyz_m[2]);
  return vpHomogeneousMatrix(t, R);
}

vpHomogeneousMatrix CameraModel::cameraLinkToOptical() {
  // Columns: the optical x, y, z axes in camera_link.
  vpRotationMatrix R;
  const double m[3][3] = {{0, -1, 0}, {-1, 0, 0}, {0, 0, -1}};
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) R[i][j] = m[i][j];
  return vpHomogeneousMatrix(vpTranslationVector(0, 0, 0), R);
}

vpHomogeneousMatrix CameraModel::baseToOptical() const {
  return baseToCameraLink() * cameraLinkToOptical();
}

void CameraModel::addGaussianNoise(vpImage<unsigned char>& image, double std_grey,
                                   std::mt19937& rng) {
  if (!std::isfinite(std_grey))
    throw std::invalid_argument("addGaussianNoise: non-finite noise std");
  if (std_grey <= 0.0) return;
  std::normal_distribution<float> noise(0.f, static_cast<float>(std_grey));
  unsigned char* px = image.bitmap;
  const unsigned n = image.getSize();
  for (unsigned i = 0; i < n; ++i) {
    const float v = std::round(px[i] + noise(rng));
    px[i] = static_cast<unsigned char>(v < 0.f ? 0.f : (v > 255.f ? 255.f : v));
  }
}

}  // namespace landing_sim
