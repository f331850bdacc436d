#include "landing_sim/lens_warp.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "landing_sim/pad_renderer.h"  // kSkyGrey

namespace landing_sim {

LensWarp::LensWarp(const landing_geometry::PinholeCamera& lens)
    : width_(lens.width), height_(lens.height) {
  // Where every raw pixel centre's ray meets the ideal image plane (in the lens' pixels).
  std::vector<Eigen::Vector2d> raw;
  raw.reserve(static_cast<std::size_t>(width_) * height_);
  for (int v = 0; v < height_; ++v) {
    for (int u = 0; u < width_; ++u) raw.emplace_back(u, v);
  }
  const std::vector<Eigen::Vector2d> ideal = lens.undistort(raw);
  double u_lo = -0.5, u_hi = width_ - 0.5, v_lo = -0.5, v_hi = height_ - 0.5;
  for (const Eigen::Vector2d& p : ideal) {
    if (!p.allFinite()) continue;
    u_lo = std::min(u_lo, p.x());
    u_hi = std::max(u_hi, p.x());
    v_lo = std::min(v_lo, p.y());
    v_hi = std::max(v_hi, p.y());
  }
  // Bounded: at most kMaxIdealScale times the raw image, centred on the principal point.
  const double max_u = kMaxIdealScale * width_ / 2.0, max_v = kMaxIdealScale * height_ / 2.0;
  u_lo = std::max(u_lo, lens.cx - max_u);
  u_hi = std::min(u_hi, lens.cx + max_u);
  v_lo = std::max(v_lo, lens.cy - max_v);
  v_hi = std::min(v_hi, lens.cy + max_v);
  // Ideal pixel (i, j) is lens pixel (u_lo + 0.5 + i, v_lo + 0.5 + j), one more on each side
  // for the bilinear taps.
  const double u0 = std::floor(u_lo) - 1.0, v0 = std::floor(v_lo) - 1.0;
  ideal_width_ = static_cast<int>(std::ceil(u_hi) - u0) + 2;
  ideal_height_ = static_cast<int>(std::ceil(v_hi) - v0) + 2;
  ideal_.initPersProjWithoutDistortion(lens.fx, lens.fy, lens.cx - u0, lens.cy - v0);

  taps_.resize(raw.size());
  for (std::size_t k = 0; k < raw.size(); ++k) {
    const double x = ideal[k].x() - u0, y = ideal[k].y() - v0;
    if (!(x >= 0.0 && y >= 0.0 && x < ideal_width_ - 1 && y < ideal_height_ - 1)) continue;
    const int i = static_cast<int>(x), j = static_cast<int>(y);
    taps_[k].index = j * ideal_width_ + i;
    taps_[k].wx = static_cast<float>(x - i);
    taps_[k].wy = static_cast<float>(y - j);
  }
}

void LensWarp::apply(const vpImage<unsigned char>& ideal, vpImage<unsigned char>& raw) const {
  if (static_cast<int>(ideal.getWidth()) != ideal_width_ ||
      static_cast<int>(ideal.getHeight()) != ideal_height_) {
    throw std::invalid_argument("LensWarp::apply: the ideal image is not idealWidth x idealHeight");
  }
  raw.resize(static_cast<unsigned>(height_), static_cast<unsigned>(width_));
  const unsigned char* src = ideal.bitmap;
  unsigned char* dst = raw.bitmap;
  for (std::size_t k = 0; k < taps_.size(); ++k) {
    const Tap& t = taps_[k];
    if (t.index < 0) {
      dst[k] = kSkyGrey;  // beyond the ideal image: the renderer's sky
      continue;
    }
    const unsigned char* p = src + t.index;
    const float top = p[0] + t.wx * (p[1] - p[0]);
    const float bottom = p[ideal_width_] + t.wx * (p[ideal_width_ + 1] - p[ideal_width_]);
    dst[k] = static_cast<unsigned char>(top + t.wy * (bottom - top) + 0.5f);
  }
}

}  // namespace landing_sim
