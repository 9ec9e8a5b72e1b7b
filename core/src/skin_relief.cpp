#include "skin_relief.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "mien/face_frame.h"
#include "smoothstep.h"

namespace mien::detail {

namespace {

// FCP30 (docs/fcp30.md): brows 0-9, inner brows 4 and 5.
constexpr double kNoise = 0.01;
constexpr int kBrowLInner = 4, kBrowRInner = 5, kBrowLOuter = 0, kBrowROuter = 9;


double luma_of(const Image& photo, int x, int y) {
  if (photo.channels < 3) return photo.at(x, y, 0);
  return 0.299 * photo.at(x, y, 0) + 0.587 * photo.at(x, y, 1) + 0.114 * photo.at(x, y, 2);
}

/// Separable Gaussian along x (horizontal) or y of a w x h float grid, clamped edges.
std::vector<float> blur(const std::vector<float>& in, int w, int h, double sigma, bool horizontal) {
  if (sigma < 0.3) return in;
  const int r = static_cast<int>(std::ceil(3 * sigma));
  std::vector<float> kernel(static_cast<std::size_t>(2 * r + 1));
  double sum = 0;
  for (int i = -r; i <= r; ++i) sum += kernel[static_cast<std::size_t>(i + r)] = static_cast<float>(std::exp(-0.5 * i * i / (sigma * sigma)));
  for (float& k : kernel) k = static_cast<float>(k / sum);
  std::vector<float> out(in.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double acc = 0;
      for (int i = -r; i <= r; ++i) {
        const int sx = horizontal ? std::clamp(x + i, 0, w - 1) : x;
        const int sy = horizontal ? y : std::clamp(y + i, 0, h - 1);
        acc += kernel[static_cast<std::size_t>(i + r)] * in[static_cast<std::size_t>(sy) * w + sx];
      }
      out[static_cast<std::size_t>(y) * w + x] = static_cast<float>(acc);
    }
  return out;
}

double bilinear(const std::vector<float>& grid, int x0, int y0, int w, int h, Vec2 p, double outside) {
  const double fx = p.x - 0.5 - x0, fy = p.y - 0.5 - y0;
  if (fx < 0 || fy < 0 || fx > w - 1 || fy > h - 1) return outside;
  const int ix = std::min(static_cast<int>(fx), w - 2 < 0 ? 0 : w - 2);
  const int iy = std::min(static_cast<int>(fy), h - 2 < 0 ? 0 : h - 2);
  const int jx = std::min(ix + 1, w - 1), jy = std::min(iy + 1, h - 1);
  const double ax = fx - ix, ay = fy - iy;
  const auto g = [&](int x, int y) { return static_cast<double>(grid[static_cast<std::size_t>(y) * w + x]); };
  return (g(ix, iy) * (1 - ax) + g(jx, iy) * ax) * (1 - ay) + (g(ix, jy) * (1 - ax) + g(jx, jy) * ax) * ay;
}

}  // namespace

bool WarpInverse::at(int x, int y, Vec2& out) const {
  const int lx = x - x0, ly = y - y0;
  if (lx < 0 || ly < 0 || lx >= width || ly >= height) return false;
  const std::size_t i = static_cast<std::size_t>(ly) * width + lx;
  if (!valid[i]) return false;
  out = source[i];
  return true;
}

WarpInverse invert_warp(const Mesh& mesh, const std::vector<Vec2>& moved, int x0, int y0, int x1, int y1) {
  WarpInverse inv;
  inv.x0 = x0, inv.y0 = y0, inv.width = std::max(0, x1 - x0), inv.height = std::max(0, y1 - y0);
  inv.source.assign(static_cast<std::size_t>(inv.width) * inv.height, Vec2{0, 0});
  inv.valid.assign(inv.source.size(), 0);
  if (moved.size() != mesh.vertices.size()) return inv;
  for (const Triangle& t : mesh.triangles) {
    const Vec2 a = moved[static_cast<std::size_t>(t[0])], b = moved[static_cast<std::size_t>(t[1])],
               c = moved[static_cast<std::size_t>(t[2])];
    const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (std::abs(area) < 1e-9) continue;
    const int bx0 = std::max(x0, static_cast<int>(std::floor(std::min({a.x, b.x, c.x}))));
    const int bx1 = std::min(x1, static_cast<int>(std::ceil(std::max({a.x, b.x, c.x}))) + 1);
    const int by0 = std::max(y0, static_cast<int>(std::floor(std::min({a.y, b.y, c.y}))));
    const int by1 = std::min(y1, static_cast<int>(std::ceil(std::max({a.y, b.y, c.y}))) + 1);
    const Vec2 sa = mesh.vertices[static_cast<std::size_t>(t[0])], sb = mesh.vertices[static_cast<std::size_t>(t[1])],
               sc = mesh.vertices[static_cast<std::size_t>(t[2])];
    for (int y = by0; y < by1; ++y)
      for (int x = bx0; x < bx1; ++x) {
        const Vec2 p{x + 0.5, y + 0.5};
        const double wb = ((p.x - a.x) * (c.y - a.y) - (p.y - a.y) * (c.x - a.x)) / area;
        const double wc = ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / area;
        const double wa = 1 - wb - wc;
        if (wa < -1e-9 || wb < -1e-9 || wc < -1e-9) continue;
        const std::size_t i = static_cast<std::size_t>(y - y0) * inv.width + (x - x0);
        if (inv.valid[i]) continue;  // the first triangle wins, as on a fold-free mesh any does
        inv.source[i] = wa * sa + wb * sb + wc * sc;
        inv.valid[i] = 1;
      }
  }
  return inv;
}

std::array<double, 3> skin_tone(const Image& photo, const Shape& neutral) {
  std::array<double, 3> ref{};
  if (photo.empty() || neutral.size() < 10) return ref;
  // The median of a patch between the inner brows: bare skin on every face, unlike the
  // upper forehead under a fringe or the cheeks under a beard.
  const FaceFrame frame = FaceFrame::of(neutral);
  const Shape n = frame.to_normalized(neutral);
  const Vec2 glabella = 0.5 * (n[kBrowLInner] + n[kBrowRInner]);
  std::array<std::vector<double>, 3> patch;
  const int colours = photo.channels >= 3 ? 3 : 1;
  for (double dy = -0.08; dy <= 0.081; dy += 0.04)
    for (double dx = -0.10; dx <= 0.101; dx += 0.025) {
      const Vec2 p = frame.from_normalized(glabella + Vec2{dx, dy});
      const int px = std::clamp(static_cast<int>(p.x), 0, photo.width - 1), py = std::clamp(static_cast<int>(p.y), 0, photo.height - 1);
      for (int c = 0; c < colours; ++c) patch[static_cast<std::size_t>(c)].push_back(photo.at(px, py, c));
    }
  for (int c = 0; c < colours; ++c) {
    auto& v = patch[static_cast<std::size_t>(c)];
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    ref[static_cast<std::size_t>(c)] = v[v.size() / 2];
  }
  if (colours == 1) ref[1] = ref[2] = ref[0];
  return ref;
}

double ForeheadSkin::valley_at(Vec2 p) const { return empty() ? 0.0 : bilinear(valley, x0, y0, width, height, p, 0.0); }
double ForeheadSkin::skin_at(Vec2 p) const { return empty() ? 1.0 : bilinear(skin, x0, y0, width, height, p, 1.0); }

ForeheadSkin read_forehead(const Image& photo, const Shape& neutral) {
  ForeheadSkin f;
  if (photo.empty() || neutral.size() < 10) return f;
  const FaceFrame frame = FaceFrame::of(neutral);
  const Shape n = frame.to_normalized(neutral);
  double brow_low = n[0].y, brow_high = n[0].y;
  for (int i = 0; i < 10; ++i) brow_low = std::min(brow_low, n[i].y), brow_high = std::max(brow_high, n[i].y);
  // The box: the brows' width and a little more, from just below the brows to 1.6 base
  // above their highest point (the forehead lines' reach; the hairline may come first).
  Vec2 lo{1e18, 1e18}, hi{-1e18, -1e18};
  for (const Vec2 corner : {Vec2{n[kBrowLOuter].x - 0.3, brow_low - 0.1}, Vec2{n[kBrowROuter].x + 0.3, brow_low - 0.1},
                            Vec2{n[kBrowLOuter].x - 0.3, brow_high + 1.6}, Vec2{n[kBrowROuter].x + 0.3, brow_high + 1.6}}) {
    const Vec2 px = frame.from_normalized(corner);
    lo = glm::min(lo, px), hi = glm::max(hi, px);
  }
  const int x0 = std::max(0, static_cast<int>(std::floor(lo.x))), y0 = std::max(0, static_cast<int>(std::floor(lo.y)));
  const int x1 = std::min(photo.width, static_cast<int>(std::ceil(hi.x))),
            y1 = std::min(photo.height, static_cast<int>(std::ceil(hi.y)));
  if (x1 - x0 < 4 || y1 - y0 < 4) return f;
  const int w = x1 - x0, h = y1 - y0;
  f.x0 = x0, f.y0 = y0, f.width = w, f.height = h;

  const std::array<double, 3> ref = skin_tone(photo, neutral);
  const int colours = photo.channels >= 3 ? 3 : 1;
  const double ref_luma = std::max(20.0, 0.299 * ref[0] + 0.587 * ref[1] + 0.114 * ref[2]);

  std::vector<float> luma(static_cast<std::size_t>(w) * h), skin(luma.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      const double l = luma_of(photo, x0 + x, y0 + y);
      luma[i] = static_cast<float>(l);
      // Chromaticity (luma-normalized colour) tells hair and background from skin in
      // shadow or highlight; a much darker pixel is hair or brow whatever its hue.
      double chroma = 0;
      if (colours == 3)
        for (int c = 0; c < 3; ++c) {
          const double d = photo.at(x0 + x, y0 + y, c) / std::max(1.0, l) - ref[static_cast<std::size_t>(c)] / ref_luma;
          chroma += d * d;
        }
      const double dark = l / ref_luma;
      skin[i] = static_cast<float>((1 - smoothstep(0.010, 0.035, chroma)) * smoothstep(0.62, 0.82, dark) *
                                   (1 - smoothstep(1.35, 1.6, dark)));
    }
  // Creases are horizontal: smooth along them (pores and noise go), then compare each
  // place with its surroundings above and below.
  const double base = frame.base;
  const std::vector<float> along = blur(blur(luma, w, h, 0.08 * base, true), w, h, 0.012 * base, false);
  const std::vector<float> around = blur(along, w, h, 0.09 * base, false);
  f.skin = blur(blur(skin, w, h, 0.04 * base, true), w, h, 0.04 * base, false);
  f.valley.resize(luma.size());
  double sum = 0, weight = 0;
  for (std::size_t i = 0; i < luma.size(); ++i) {
    // Below kNoise a valley is the skin's grain or the JPEG's, not a crease.
    const double v = std::max(0.0, static_cast<double>(around[i] - along[i]) / std::max(1.0f, around[i]) - kNoise);
    // A valley at the edge of hair or brow is the edge, not a crease.
    f.valley[i] = static_cast<float>(std::min(0.15, v) * f.skin[i] * f.skin[i]);
    sum += f.valley[i] * f.skin[i];
    weight += f.skin[i];
  }
  f.roughness = weight > 0 ? sum / weight : 0.0;
  return f;
}

}  // namespace mien::detail
