#include "landing_sim/camera_model.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "landing_geometry/frames.h"
#include "landing_geometry/visp.h"

namespace landing_sim {
namespace {

template <typename T>
std::string bad(const char* key, const char* rule, const T& value) {
  std::ostringstream msg;
  msg << "camera." << key << " must be " << rule << ", got " << value;
  return msg.str();
}

// Inverse of the standard normal CDF: Acklam's rational approximation (relative
// error 1.2e-9) polished by one Halley step on std::erfc.
double normalQuantile(double p) {
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  const double p_low = 0.02425;
  double x;
  if (p < p_low || p > 1.0 - p_low) {
    const double q = std::sqrt(-2.0 * std::log(p < 0.5 ? p : 1.0 - p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
    if (p > 0.5) x = -x;
  } else {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  }
  const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
  const double u = e * std::sqrt(2.0 * M_PI) * std::exp(x * x / 2.0);
  return x - u / (1.0 + x * u / 2.0);
}

// N(0, 1) quantiles at the 65536 probabilities (i + 0.5) / 65536, scaled to unit
// variance: indexing it with 16 uniform random bits draws a Gaussian to 2^-16
// probability resolution (tails end at 4.3 sigma), ~10x cheaper per pixel than
// std::normal_distribution, which made noise cost as much as rendering a frame.
const std::vector<float>& normalQuantiles() {
  static const std::vector<float> table = [] {
    const int n = 1 << 16;
    std::vector<double> z(n);
    double sum2 = 0.0;
    for (int i = 0; i < n; ++i) {
      z[i] = normalQuantile((i + 0.5) / n);
      sum2 += z[i] * z[i];
    }
    const double scale = 1.0 / std::sqrt(sum2 / n);
    std::vector<float> out(n);
    for (int i = 0; i < n; ++i) out[i] = static_cast<float>(z[i] * scale);
    return out;
  }();
  return table;
}

}  // namespace

landing_geometry::PinholeCamera calibrate(const landing_geometry::PinholeCamera& lens,
                                          const CalibrationError& e) {
  landing_geometry::PinholeCamera c = lens;
  c.fx *= 1.0 + e.fx_rel;
  c.fy *= 1.0 + e.fy_rel;
  c.cx += e.cx_px;
  c.cy += e.cy_px;
  for (std::size_t i = 0; i < e.distortion.size() && i < c.distortion.size(); ++i) {
    c.distortion[i] += e.distortion[i];
  }
  return c;
}

namespace {

// The true camera of a block: the field of view's pinhole with the block's lens (a model
// name validateCameraConfig refused leaves plumb_bob).
landing_geometry::PinholeCamera lensOf(const CameraConfig& c) {
  landing_geometry::PinholeCamera lens =
      landing_geometry::PinholeCamera::fromFieldOfView(c.width, c.height, c.hfov_deg);
  landing_geometry::distortionModelOf(c.distortion_model, &lens.model);
  lens.distortion = c.distortion;
  return lens;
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
  landing_geometry::DistortionModel model;
  if (!landing_geometry::distortionModelOf(c.distortion_model, &model)) {
    return bad("distortion_model", "plumb_bob, rational_polynomial or equidistant",
               c.distortion_model);
  }
  const landing_geometry::PinholeCamera lens = lensOf(c);
  const std::string lens_problem = lens.invalidReason();
  if (!lens_problem.empty()) return "camera.distortion: " + lens_problem;
  const CalibrationError& e = c.calibration_error;
  for (double v : {e.fx_rel, e.fy_rel, e.cx_px, e.cy_px})
    if (!std::isfinite(v)) return bad("calibration_error", "finite", v);
  if (!e.distortion.empty() && e.distortion.size() != c.distortion.size()) {
    return "camera.calibration_error.distortion must have as many coefficients as "
           "camera.distortion (" +
           std::to_string(c.distortion.size()) + "), got " + std::to_string(e.distortion.size());
  }
  const std::string calibrated_problem = calibrate(lens, e).invalidReason();
  if (!calibrated_problem.empty()) return "camera.calibration_error: " + calibrated_problem;
  return {};
}

CameraModel::CameraModel(const CameraConfig& config) : config_(config) {
  const std::string error = validateCameraConfig(config);
  if (!error.empty()) throw std::invalid_argument(error);
  pinhole_ = lensOf(config);
  calibrated_ = calibrate(pinhole_, config.calibration_error);
  intrinsics_ = landing_geometry::toVisp(pinhole_);
}

vpHomogeneousMatrix CameraModel::baseToCameraLink() const {
  return landing_geometry::toVisp(
      landing_geometry::mountInBase(config_.mount_rpy_deg, config_.mount_xyz_m));
}

vpHomogeneousMatrix CameraModel::cameraLinkToOptical() {
  return landing_geometry::toVisp(landing_geometry::downwardOpticalInCameraLink());
}

vpHomogeneousMatrix CameraModel::baseToOptical() const {
  return baseToCameraLink() * cameraLinkToOptical();
}

void CameraModel::addGaussianNoise(vpImage<unsigned char>& image, double std_grey,
                                   std::mt19937& rng) {
  if (!std::isfinite(std_grey))
    throw std::invalid_argument("addGaussianNoise: non-finite noise std");
  if (std_grey <= 0.0) return;
  // Pixels are integers, so round(p + x) = p + round(x): the rounded noise values
  // are tabulated once per std (per thread) and each pixel is an add and a clamp.
  thread_local double table_std = -1.0;
  thread_local std::vector<std::int16_t> offsets;
  if (std_grey != table_std) {
    const std::vector<float>& z = normalQuantiles();
    offsets.resize(z.size());
    for (std::size_t k = 0; k < z.size(); ++k)
      offsets[k] =
          static_cast<std::int16_t>(std::max(-512.0, std::min(512.0, std::round(std_grey * z[k]))));
    table_std = std_grey;
  }
  unsigned char* px = image.bitmap;
  const unsigned n = image.getSize();
  auto noisy = [&](unsigned char p, std::uint32_t index) {
    const int v = p + offsets[index];
    return static_cast<unsigned char>(v < 0 ? 0 : (v > 255 ? 255 : v));
  };
  unsigned i = 0;
  for (; i + 1 < n; i += 2) {  // one 32-bit draw = two 16-bit quantile indices
    const std::uint32_t r = static_cast<std::uint32_t>(rng());
    px[i] = noisy(px[i], r & 0xffffu);
    px[i + 1] = noisy(px[i + 1], r >> 16);
  }
  if (i < n) px[i] = noisy(px[i], static_cast<std::uint32_t>(rng()) & 0xffffu);
}

}  // namespace landing_sim
