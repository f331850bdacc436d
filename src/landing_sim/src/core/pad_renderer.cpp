// Ray-casting renderer of the landing pad. Each pixel's ray is intersected with
// the pad plane and the ground plane (the exact planar homography per plane that
// vpImageSimulator computes too), and the texture is sampled with trilinear
// mip-mapping sized to the pixel's footprint on the plane, so that a tag seen from
// far away is area-averaged like a real sensor does instead of aliasing (ViSP's
// vpImageSimulator samples bilinearly at every distance, draws one quad and no
// ground, and costs more per pad pixel: see landing_sim_render_bench).
#include "landing_sim/pad_renderer.h"

#include <apriltag/apriltag.h>
#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagStandard41h12.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <sstream>
#include <stdexcept>

#include "landing_geometry/visp.h"

namespace landing_sim {
namespace {

// log2(x) for x > 0 within 0.005: exponent from the float's bits, a quadratic for
// the mantissa. std::log2 per pixel would dominate the render cost; the error only
// nudges the blend weight between two mip levels.
inline float fastLog2(float x) {
  std::uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const float exponent = static_cast<float>(static_cast<int>((bits >> 23) & 0xff) - 128);
  bits = (bits & 0x007fffffu) | 0x3f800000u;  // mantissa m in [1, 2)
  float m;
  std::memcpy(&m, &bits, sizeof m);
  return exponent + (-0.34484843f * m + 2.02466578f) * m - 0.67487759f;  // fit + 1
}

inline int floorToInt(double v) {
  const int i = static_cast<int>(v);
  return i - (v < i);
}

// A mip-mapped grey texture on a plane. Level 0 texel (col, row) covers plane
// coordinates x in x0 + [col, col+1] / texels_per_m, y in y0 - [row, row+1] / texels_per_m
// (rows run towards -y, as an image seen from above with +y up). A wrapping
// (tiling) texture must have power-of-two sides.
class MipTexture {
 public:
  MipTexture(int width, int height, std::vector<std::uint8_t> level0, double texels_per_m,
             double x0, double y0, bool wrap)
      : texels_per_m_(texels_per_m),
        log2_texels_per_m_(static_cast<float>(std::log2(texels_per_m))),
        x0_(x0),
        y0_(y0),
        mean_(0.f) {
    if (wrap && ((width & (width - 1)) != 0 || (height & (height - 1)) != 0))
      throw std::logic_error("MipTexture: a tiling texture needs power-of-two sides");
    levels_.push_back(Level{width, height, std::move(level0)});
    while (levels_.back().w > 1 || levels_.back().h > 1) levels_.push_back(halve(levels_.back()));
    mean_ = levels_.back().px[0];
  }

  int width() const { return levels_[0].w; }
  int height() const { return levels_[0].h; }
  const std::uint8_t* level0() const { return levels_[0].px.data(); }

  // Grey level at plane point (x, y) for a pixel whose footprint on the plane is
  // 2^log2_footprint metres: trilinear between the two mip levels whose texels
  // bracket the footprint. kWrap must match the texture's wrap flag (it is a
  // template argument so that the per-pixel path has no branch on it).
  template <bool kWrap>
  float sample(double x, double y, float log2_footprint) const {
    const float lod = log2_footprint + log2_texels_per_m_;
    const double col = (x - x0_) * texels_per_m_;
    const double row = (y0_ - y) * texels_per_m_;
    if (lod <= 0.25f) return bilinear<kWrap>(levels_[0], col - 0.5, row - 0.5);
    const int top = static_cast<int>(levels_.size()) - 1;
    if (!(lod < static_cast<float>(top))) return mean_;  // also catches NaN
    const int l = static_cast<int>(lod);
    // Blend the two levels only across the middle half of each octave and take the
    // nearer level alone elsewhere ("brilinear"): half the texel fetches, and the
    // filter stays symmetric, so edges do not move.
    const float f = (lod - static_cast<float>(l) - 0.25f) * 2.f;
    const double scale = 1.0 / static_cast<double>(1 << l);
    if (f <= 0.f) return bilinear<kWrap>(levels_[l], col * scale - 0.5, row * scale - 0.5);
    const float b =
        bilinear<kWrap>(levels_[l + 1], col * scale * 0.5 - 0.5, row * scale * 0.5 - 0.5);
    if (f >= 1.f) return b;
    const float a = bilinear<kWrap>(levels_[l], col * scale - 0.5, row * scale - 0.5);
    return a + f * (b - a);
  }

 private:
  struct Level {
    int w, h;
    std::vector<std::uint8_t> px;
  };

  static Level halve(const Level& in) {
    Level out{(in.w + 1) / 2, (in.h + 1) / 2, {}};
    out.px.resize(static_cast<std::size_t>(out.w) * out.h);
    for (int r = 0; r < out.h; ++r) {
      const int r0 = 2 * r, r1 = std::min(2 * r + 1, in.h - 1);
      for (int c = 0; c < out.w; ++c) {
        const int c0 = 2 * c, c1 = std::min(2 * c + 1, in.w - 1);
        const int sum = in.px[r0 * in.w + c0] + in.px[r0 * in.w + c1] + in.px[r1 * in.w + c0] +
                        in.px[r1 * in.w + c1];
        out.px[r * out.w + c] = static_cast<std::uint8_t>((sum + 2) / 4);
      }
    }
    return out;
  }

  // Bilinear interpolation at texel-centre coordinates (c, r): texel (0, 0) has its
  // centre at (0, 0). Clamps to the edge, or wraps for a tiling texture.
  template <bool kWrap>
  float bilinear(const Level& lv, double c, double r) const {
    int c0, r0, c1, r1;
    float fc, fr;
    if (kWrap) {
      if (!(std::abs(c) < 1e9 && std::abs(r) < 1e9)) return mean_;
      c0 = floorToInt(c);
      r0 = floorToInt(r);
      fc = static_cast<float>(c - c0);
      fr = static_cast<float>(r - r0);
      c1 = (c0 + 1) & (lv.w - 1);
      r1 = (r0 + 1) & (lv.h - 1);
      c0 &= lv.w - 1;
      r0 &= lv.h - 1;
    } else {
      c = std::min(std::max(c, 0.0), static_cast<double>(lv.w - 1));
      r = std::min(std::max(r, 0.0), static_cast<double>(lv.h - 1));
      c0 = static_cast<int>(c);
      r0 = static_cast<int>(r);
      fc = static_cast<float>(c - c0);
      fr = static_cast<float>(r - r0);
      c1 = std::min(c0 + 1, lv.w - 1);
      r1 = std::min(r0 + 1, lv.h - 1);
    }
    const std::uint8_t* row0 = &lv.px[static_cast<std::size_t>(r0) * lv.w];
    const std::uint8_t* row1 = &lv.px[static_cast<std::size_t>(r1) * lv.w];
    const float top = row0[c0] + fc * (row0[c1] - row0[c0]);
    const float bottom = row1[c0] + fc * (row1[c1] - row1[c0]);
    return top + fr * (bottom - top);
  }

  std::vector<Level> levels_;
  double texels_per_m_;
  float log2_texels_per_m_;
  double x0_, y0_;
  float mean_;
};

// The tag families the renderer can draw, by the names ViSP and the scenario use.
struct FamilyEntry {
  const char* name;
  apriltag_family_t* (*create)();
  void (*destroy)(apriltag_family_t*);
};
constexpr FamilyEntry kFamilies[] = {
    {"tag36h11", tag36h11_create, tag36h11_destroy},
    {"tag25h9", tag25h9_create, tag25h9_destroy},
    {"tag16h5", tag16h5_create, tag16h5_destroy},
    {"tagStandard41h12", tagStandard41h12_create, tagStandard41h12_destroy},
};

// A tag's printed pattern: bits[row * n + col], row 0 at the top, 255 = white.
struct TagPattern {
  int n = 0;            // pattern width in bits, white border included
  int n_at_border = 0;  // width of the black square in bits (what "size" measures)
  std::vector<std::uint8_t> bits;
};

TagPattern makePattern(const std::string& family, int id) {
  const FamilyEntry* entry = nullptr;
  for (const auto& f : kFamilies)
    if (family == f.name) entry = &f;
  if (entry == nullptr) {
    throw std::invalid_argument("PadRenderer: unknown tag family '" + family +
                                "' (known: tag36h11, tag25h9, tag16h5, tagStandard41h12)");
  }
  std::unique_ptr<apriltag_family_t, void (*)(apriltag_family_t*)> tf(entry->create(),
                                                                      entry->destroy);
  if (id < 0 || static_cast<std::uint32_t>(id) >= tf->ncodes) {
    std::ostringstream msg;
    msg << "PadRenderer: tag id " << id << " outside family " << family << " (0.." << tf->ncodes - 1
        << ")";
    throw std::invalid_argument(msg.str());
  }
  image_u8_t* im = apriltag_to_image(tf.get(), id);
  TagPattern p;
  p.n = tf->total_width;
  p.n_at_border = tf->width_at_border;
  p.bits.resize(static_cast<std::size_t>(p.n) * p.n);
  for (int r = 0; r < p.n; ++r)
    for (int c = 0; c < p.n; ++c) p.bits[r * p.n + c] = im->buf[r * im->stride + c];
  image_u8_destroy(im);
  return p;
}

double printedSize(const TagPattern& p, double size) { return size * p.n / p.n_at_border; }

// Procedural ground: a few octaves of smooth periodic value noise (grass, gravel,
// patches), grey 60..170, tiling every `size / texels_per_m` metres. Deterministic.
std::vector<std::uint8_t> makeGround(int size) {
  std::mt19937 rng(20170501u);
  std::vector<float> acc(static_cast<std::size_t>(size) * size, 0.f);
  float amplitude_sum = 0.f;
  float amplitude = 1.f;
  for (int cells = 4; cells <= size / 2; cells *= 2, amplitude *= 0.6f) {
    std::vector<float> lattice(static_cast<std::size_t>(cells) * cells);
    for (auto& v : lattice) v = static_cast<float>(rng()) / 4294967296.f;
    const float step = static_cast<float>(cells) / size;
    for (int r = 0; r < size; ++r) {
      const float fy = r * step;
      const int y0 = static_cast<int>(fy) % cells, y1 = (y0 + 1) % cells;
      float ty = fy - std::floor(fy);
      ty = ty * ty * (3.f - 2.f * ty);  // smoothstep: no visible lattice creases
      for (int c = 0; c < size; ++c) {
        const float fx = c * step;
        const int x0 = static_cast<int>(fx) % cells, x1 = (x0 + 1) % cells;
        float tx = fx - std::floor(fx);
        tx = tx * tx * (3.f - 2.f * tx);
        const float top =
            lattice[y0 * cells + x0] + tx * (lattice[y0 * cells + x1] - lattice[y0 * cells + x0]);
        const float bottom =
            lattice[y1 * cells + x0] + tx * (lattice[y1 * cells + x1] - lattice[y1 * cells + x0]);
        acc[r * size + c] += amplitude * (top + ty * (bottom - top));
      }
    }
    amplitude_sum += amplitude;
  }
  std::vector<std::uint8_t> out(acc.size());
  for (std::size_t i = 0; i < acc.size(); ++i)
    out[i] = static_cast<std::uint8_t>(60.f + 110.f * acc[i] / amplitude_sum + 0.5f);
  return out;
}

constexpr int kGroundTexels = 512;
constexpr double kGroundTexelsPerM = 50.0;  // 2 cm texels, the tile repeats every 10.24 m
constexpr int kSupersample = 4;             // per texel axis when drawing the tags

// A plane seen from the camera: rotation plane <- camera and the camera centre,
// both in plane coordinates.
struct PlaneView {
  double r[9];
  double o[3];
  bool visible;  // camera strictly above the textured (z up) side
};

PlaneView planeView(const vpHomogeneousMatrix& cMx) {
  const vpHomogeneousMatrix xMc = cMx.inverse();
  PlaneView p{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) p.r[3 * i + j] = xMc[i][j];
    p.o[i] = xMc[i][3];
  }
  p.visible = p.o[2] > 1e-9;
  return p;
}

// Pixels [u0, u1) x [v0, v1) that can see the pad, so that the pad-plane ray test is
// skipped elsewhere: the projected square's bounding box (plus a pixel), or the
// whole image when a corner is behind the camera (its projection is not bounded).
struct PixelBox {
  int u0 = 0, u1 = 0, v0 = 0, v1 = 0;
};

PixelBox padBox(const vpCameraParameters& cam, const vpHomogeneousMatrix& cMp, double half,
                int width, int height) {
  double umin = HUGE_VAL, umax = -HUGE_VAL, vmin = HUGE_VAL, vmax = -HUGE_VAL;
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      double c[3];
      for (int i = 0; i < 3; ++i) c[i] = cMp[i][0] * sx * half + cMp[i][1] * sy * half + cMp[i][3];
      if (c[2] <= 1e-6) return PixelBox{0, width, 0, height};
      const double u = cam.get_u0() + cam.get_px() * c[0] / c[2];
      const double v = cam.get_v0() + cam.get_py() * c[1] / c[2];
      umin = std::min(umin, u);
      umax = std::max(umax, u);
      vmin = std::min(vmin, v);
      vmax = std::max(vmax, v);
    }
  }
  auto clampTo = [](double x, int hi) {
    return static_cast<int>(std::min(std::max(x, 0.0), static_cast<double>(hi)));
  };
  return PixelBox{clampTo(std::floor(umin) - 1, width), clampTo(std::ceil(umax) + 2, width),
                  clampTo(std::floor(vmin) - 1, height), clampTo(std::ceil(vmax) + 2, height)};
}

// Where a pixel's ray meets a plane: plane point (x, y), depth s along the optical
// axis (the ray is ((u - u0)/px, (v - v0)/py, 1) in the camera, so s is the same for
// every plane), and log2 of the pixel's footprint on the plane, in metres.
struct RayHit {
  double x, y, s;
  float log2_footprint;
};

// Pixels are processed in spans of kSpan along a row. The hit is exact at both ends
// of a span; inside it is interpolated linearly when the span's depth ratio r keeps
// the interpolation error, 4 |r - 1| / (r + 1) px at mid-span for 8 px, below 1/32
// px, else computed exactly per pixel (steep views, the horizon, plane edges).
constexpr int kSpan = 8;
constexpr double kMaxSpanDepthChange = 1.0 / 64.0;

class PlaneRays {
 public:
  PlaneRays(const PlaneView& plane, double ipx, double ipy) : p_(plane) {
    rotate(ipx, 0.0, 0.0, a_);
    rotate(0.0, ipy, 0.0, b_);
  }

  void startRow(double xc0, double yc) {
    rotate(xc0, yc, 1.0, d0_);
    u0_ = -2 * kSpan;  // no previous span on this row
  }

  void startSpan(int u0) {
    if (u0 == u0_ + kSpan) {  // starts where the previous span ended: reuse that hit
      ok0_ = ok1_;
      h0_ = h1_;
    } else {
      ok0_ = exact(u0, h0_);
    }
    u0_ = u0;
    ok1_ = exact(u0 + kSpan, h1_);
    linear_ =
        ok0_ && ok1_ && std::abs(h1_.s - h0_.s) <= kMaxSpanDepthChange * std::min(h0_.s, h1_.s);
    if (linear_) {
      const double k = 1.0 / kSpan;
      step_ = RayHit{(h1_.x - h0_.x) * k, (h1_.y - h0_.y) * k, (h1_.s - h0_.s) * k,
                     (h1_.log2_footprint - h0_.log2_footprint) * static_cast<float>(k)};
    }
  }

  // Hit of the span's k-th pixel; false when its ray misses the textured side.
  bool hit(int k, RayHit& h) const {
    if (!linear_) return exact(u0_ + k, h);
    h = RayHit{h0_.x + k * step_.x, h0_.y + k * step_.y, h0_.s + k * step_.s,
               h0_.log2_footprint + k * step_.log2_footprint};
    return true;
  }

 private:
  void rotate(double x, double y, double z, double* out) const {
    const double* r = p_.r;
    out[0] = r[0] * x + r[1] * y + r[2] * z;
    out[1] = r[3] * x + r[4] * y + r[5] * z;
    out[2] = r[6] * x + r[7] * y + r[8] * z;
  }

  // X = o + s d with s = -o_z / d_z; the footprint is the longer of |dX/du| and
  // |dX/dv|, where dX/du = s (a - (a_z / d_z) d), a = dd/du (b = dd/dv likewise).
  bool exact(int u, RayHit& h) const {
    const double d[3] = {d0_[0] + u * a_[0], d0_[1] + u * a_[1], d0_[2] + u * a_[2]};
    if (!p_.visible || !(d[2] < 0.0)) return false;
    const double inv_dz = 1.0 / d[2];
    const double s = -p_.o[2] * inv_dz;
    const double ka = a_[2] * inv_dz, kb = b_[2] * inv_dz;
    const double ux = s * (a_[0] - ka * d[0]), uy = s * (a_[1] - ka * d[1]);
    const double vx = s * (b_[0] - kb * d[0]), vy = s * (b_[1] - kb * d[1]);
    const double f2 = std::max(ux * ux + uy * uy, vx * vx + vy * vy);
    h = RayHit{p_.o[0] + s * d[0], p_.o[1] + s * d[1], s,
               0.5f * fastLog2(static_cast<float>(f2) + 1e-30f)};
    return true;
  }

  const PlaneView& p_;
  double a_[3], b_[3], d0_[3];  // dd/du, dd/dv, and d at u = 0 of the current row
  int u0_ = 0;
  RayHit h0_{}, h1_{}, step_{};
  bool ok0_ = false, ok1_ = false, linear_ = false;
};

void checkInputs(const vpCameraParameters& cam, const vpHomogeneousMatrix& cMp,
                 const vpHomogeneousMatrix& cMg) {
  for (const vpHomogeneousMatrix* m : {&cMp, &cMg})
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 4; ++j)
        if (!std::isfinite((*m)[i][j]))
          throw std::invalid_argument("PadRenderer::render: non-finite pose");
  if (!(cam.get_px() > 0.0) || !(cam.get_py() > 0.0) || !std::isfinite(cam.get_u0()) ||
      !std::isfinite(cam.get_v0()))
    throw std::invalid_argument("PadRenderer::render: invalid camera parameters");
}

}  // namespace

struct PadRenderer::Impl {
  Board board;
  std::vector<TagPattern> patterns;
  MipTexture pad;
  MipTexture ground;

  Impl(const Board& b, std::vector<TagPattern> p, MipTexture pad_tex)
      : board(b),
        patterns(std::move(p)),
        pad(std::move(pad_tex)),
        ground(kGroundTexels, kGroundTexels, makeGround(kGroundTexels), kGroundTexelsPerM, 0.0, 0.0,
               true) {}
};

namespace {

void validateBoard(const Board& board, double texture_px_per_m,
                   const std::vector<TagPattern>& patterns) {
  if (!(board.pad_size > 0.0) || !std::isfinite(board.pad_size))
    throw std::invalid_argument("PadRenderer: pad_size must be > 0");
  if (!(texture_px_per_m > 0.0) || board.pad_size * texture_px_per_m > 8192.0)
    throw std::invalid_argument("PadRenderer: texture_px_per_m must be > 0 and give <= 8192 px");
  const double half = board.pad_size / 2.0 + 1e-9;
  for (std::size_t i = 0; i < board.tags.size(); ++i) {
    const BoardTag& t = board.tags[i];
    if (!(t.size > 0.0) || !std::isfinite(t.size) || !std::isfinite(t.x) || !std::isfinite(t.y))
      throw std::invalid_argument("PadRenderer: tag " + std::to_string(t.id) +
                                  " needs a finite size > 0 and a finite position");
    const double h = printedSize(patterns[i], t.size) / 2.0;
    if (std::abs(t.x) + h > half || std::abs(t.y) + h > half)
      throw std::invalid_argument("PadRenderer: tag " + std::to_string(t.id) +
                                  " (with its white border) reaches past the pad's edge");
    for (std::size_t j = 0; j < i; ++j) {
      const BoardTag& o = board.tags[j];
      if (o.id == t.id)
        throw std::invalid_argument("PadRenderer: tag id " + std::to_string(t.id) +
                                    " appears twice on the board");
      const double ho = printedSize(patterns[j], o.size) / 2.0;
      if (std::abs(t.x - o.x) < h + ho - 1e-9 && std::abs(t.y - o.y) < h + ho - 1e-9)
        throw std::invalid_argument("PadRenderer: tags " + std::to_string(o.id) + " and " +
                                    std::to_string(t.id) + " overlap");
    }
  }
}

MipTexture makePadTexture(const Board& board, double texture_px_per_m,
                          const std::vector<TagPattern>& patterns) {
  const int n = std::max(1, static_cast<int>(std::ceil(board.pad_size * texture_px_per_m)));
  const double tpm = n / board.pad_size;  // exact: n texels span the pad
  const double x0 = -board.pad_size / 2.0, y0 = board.pad_size / 2.0;
  std::vector<std::uint8_t> px(static_cast<std::size_t>(n) * n, kPadWhite);
  for (std::size_t k = 0; k < board.tags.size(); ++k) {
    const BoardTag& t = board.tags[k];
    const TagPattern& p = patterns[k];
    const double full = printedSize(p, t.size);
    const double bit = full / p.n;
    const double left = t.x - full / 2.0, top = t.y + full / 2.0;
    const int c_begin = std::max(0, static_cast<int>(std::floor((left - x0) * tpm)));
    const int c_end = std::min(n, static_cast<int>(std::ceil((left + full - x0) * tpm)));
    const int r_begin = std::max(0, static_cast<int>(std::floor((y0 - top) * tpm)));
    const int r_end = std::min(n, static_cast<int>(std::ceil((y0 - top + full) * tpm)));
    for (int r = r_begin; r < r_end; ++r) {
      for (int c = c_begin; c < c_end; ++c) {
        // Area coverage of the texel by the pattern, supersampled: bit edges land
        // on the texture with sub-texel accuracy.
        int sum = 0;
        for (int sr = 0; sr < kSupersample; ++sr) {
          const double y = y0 - (r + (sr + 0.5) / kSupersample) / tpm;
          for (int sc = 0; sc < kSupersample; ++sc) {
            const double x = x0 + (c + (sc + 0.5) / kSupersample) / tpm;
            const int bc = static_cast<int>(std::floor((x - left) / bit));
            const int br = static_cast<int>(std::floor((top - y) / bit));
            const bool inside = bc >= 0 && bc < p.n && br >= 0 && br < p.n;
            sum += inside ? (p.bits[br * p.n + bc] ? kPadWhite : kTagBlack) : kPadWhite;
          }
        }
        px[static_cast<std::size_t>(r) * n + c] = static_cast<std::uint8_t>(
            (sum + kSupersample * kSupersample / 2) / (kSupersample * kSupersample));
      }
    }
  }
  return MipTexture(n, n, std::move(px), tpm, x0, y0, false);
}

}  // namespace

PadRenderer::PadRenderer(const Board& board, double texture_px_per_m) {
  std::vector<TagPattern> patterns;
  for (const BoardTag& t : board.tags) patterns.push_back(makePattern(board.family, t.id));
  validateBoard(board, texture_px_per_m, patterns);
  MipTexture pad = makePadTexture(board, texture_px_per_m, patterns);
  impl_ = std::make_unique<Impl>(board, std::move(patterns), std::move(pad));
}

PadRenderer::~PadRenderer() = default;

const Board& PadRenderer::board() const { return impl_->board; }

vpImage<unsigned char> PadRenderer::padTexture() const {
  const MipTexture& t = impl_->pad;
  vpImage<unsigned char> out(static_cast<unsigned>(t.height()), static_cast<unsigned>(t.width()));
  std::copy(t.level0(), t.level0() + out.getSize(), out.bitmap);
  return out;
}

vpHomogeneousMatrix PadRenderer::tagToPad(std::size_t i) const {
  if (i >= impl_->board.tags.size())
    throw std::out_of_range("PadRenderer::tagToPad: no tag " + std::to_string(i));
  return landing_geometry::toVisp(impl_->board.tagToPad(impl_->board.tags[i]));
}

Board paperBoard() {
  Board b;
  b.tags = {BoardTag{0, 0.38, 0.0, 0.0}};
  b.pad_size = 0.6;
  return b;
}

void PadRenderer::render(const vpCameraParameters& cam, const vpHomogeneousMatrix& cMp,
                         vpImage<unsigned char>& image) const {
  render(cam, cMp, cMp, image);
}

void PadRenderer::render(const vpCameraParameters& cam, const vpHomogeneousMatrix& cMp,
                         const vpHomogeneousMatrix& cMg, vpImage<unsigned char>& image) const {
  checkInputs(cam, cMp, cMg);
  const PlaneView pad = planeView(cMp);
  const PlaneView ground = planeView(cMg);
  const double half = impl_->board.pad_size / 2.0;
  const double ipx = 1.0 / cam.get_px(), ipy = 1.0 / cam.get_py();
  PlaneRays pad_rays(pad, ipx, ipy), ground_rays(ground, ipx, ipy);

  const int width = static_cast<int>(image.getWidth());
  const int height = static_cast<int>(image.getHeight());
  const PixelBox pad_box = pad.visible ? padBox(cam, cMp, half, width, height) : PixelBox{};
  for (int v = 0; v < height; ++v) {
    const double xc0 = -cam.get_u0() * ipx, yc = (v - cam.get_v0()) * ipy;
    pad_rays.startRow(xc0, yc);
    ground_rays.startRow(xc0, yc);
    const bool pad_row = v >= pad_box.v0 && v < pad_box.v1;
    unsigned char* row = image[v];
    for (int u0 = 0; u0 < width; u0 += kSpan) {
      const int n = std::min(kSpan, width - u0);
      const bool pad_span = pad_row && u0 + n > pad_box.u0 && u0 < pad_box.u1;
      if (pad_span) pad_rays.startSpan(u0);
      ground_rays.startSpan(u0);
      for (int k = 0; k < n; ++k) {
        float value = kSkyGrey;
        double s_pad = HUGE_VAL;
        RayHit h;
        if (pad_span && pad_rays.hit(k, h) && std::abs(h.x) <= half && std::abs(h.y) <= half) {
          s_pad = h.s;
          value = impl_->pad.sample<false>(h.x, h.y, h.log2_footprint);
        }
        // The pad wins ties: in the single-plane call the ground is the pad plane.
        if (ground_rays.hit(k, h) && h.s < s_pad * (1.0 - 1e-9))
          value = impl_->ground.sample<true>(h.x, h.y, h.log2_footprint);
        row[u0 + k] = static_cast<unsigned char>(value + 0.5f);
      }
    }
  }
}

}  // namespace landing_sim
