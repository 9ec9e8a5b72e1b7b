// The CPU warper: for each destination triangle, the rows of covered pixels (exact
// spans from rasterize_spans) are walked with the triangle's affine map back into the
// source, which is sampled bilinearly.
//
// Speed comes from doing per row and per triangle what can be done there:
//  - the map dst -> src is affine per triangle, so along a row the source position
//    just advances by a constant step: 32.32 fixed point, one add per pixel and per
//    axis (drift over 16384 pixels < 1e-5 pixel);
//  - bilinear weights are 12-bit fixed point (position rounded to 1/4096 pixel), blended
//    in 32-bit integers: at a texel centre the weights are exactly (4096, 0), so the
//    texel comes back bit-exact;
//  - clamping to the edge is only done for triangles whose source footprint reaches
//    the outermost half texel (a template flag, not a per-pixel branch), and the channel
//    count is a template parameter;
//  - a triangle whose vertices do not move is copied span by span.

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <thread>

#include "mien/warp.h"

namespace mien {
namespace {

constexpr int kPositionFractionBits = 32;
constexpr int kWeightBits = 12;
constexpr std::uint32_t kWeightOne = 1u << kWeightBits;
constexpr double kPositionOne = 4294967296.0;  // 2^32
/// Added to the walked position once per span, so that cutting it to kWeightBits
/// rounds to the nearest weight instead of truncating (halves the position error).
constexpr std::int64_t kWeightRounding = std::int64_t{1} << (kPositionFractionBits - kWeightBits - 1);

/// Source texel-space position (texel centres at integers: u = x - 0.5) as an affine
/// function of the destination pixel position: u = ux*x + uy*y + u0, same for v.
struct AffineMap {
  double ux, uy, u0, vx, vy, v0;
};

/// The map taking destination triangle `to` onto source triangle `from`; false when
/// `to` is degenerate.
bool triangle_map(const Vec2 from[3], const Vec2 to[3], AffineMap& m) {
  const double d00 = to[1].x - to[0].x, d01 = to[2].x - to[0].x;
  const double d10 = to[1].y - to[0].y, d11 = to[2].y - to[0].y;
  const double det = d00 * d11 - d01 * d10;
  if (det == 0.0 || !std::isfinite(det)) return false;
  const double i00 = d11 / det, i01 = -d01 / det, i10 = -d10 / det, i11 = d00 / det;
  const double s00 = from[1].x - from[0].x, s01 = from[2].x - from[0].x;
  const double s10 = from[1].y - from[0].y, s11 = from[2].y - from[0].y;
  m.ux = s00 * i00 + s01 * i10;
  m.uy = s00 * i01 + s01 * i11;
  m.vx = s10 * i00 + s11 * i10;
  m.vy = s10 * i01 + s11 * i11;
  m.u0 = from[0].x - 0.5 - m.ux * to[0].x - m.uy * to[0].y;
  m.v0 = from[0].y - 0.5 - m.vx * to[0].x - m.vy * to[0].y;
  return true;
}

std::int64_t to_fixed(double v) { return static_cast<std::int64_t>(std::llround(v * kPositionOne)); }

/// One destination row [x_begin, x_end) of a triangle, sampled from `src`.
/// Clamp = false requires every sampled position to lie in [0, W-1) x [0, H-1)
/// (texel space), so that all four texels exist.
template <int C, bool Clamp>
void warp_span(const Image& src, std::uint8_t* out, int count, std::int64_t u, std::int64_t v, std::int64_t du,
               std::int64_t dv) {
  const std::uint8_t* const base = src.pixels.data();
  const std::size_t stride = src.stride();
  const int max_x = src.width - 1, max_y = src.height - 1;
  for (int n = 0; n < count; ++n, out += C, u += du, v += dv) {
    int ix = static_cast<int>(u >> kPositionFractionBits);
    int iy = static_cast<int>(v >> kPositionFractionBits);
    const std::uint32_t fx = static_cast<std::uint32_t>(u >> (kPositionFractionBits - kWeightBits)) & (kWeightOne - 1);
    const std::uint32_t fy = static_cast<std::uint32_t>(v >> (kPositionFractionBits - kWeightBits)) & (kWeightOne - 1);
    const std::uint8_t *p00, *p01, *p10, *p11;
    if constexpr (Clamp) {
      const int x0 = std::clamp(ix, 0, max_x), x1 = std::clamp(ix + 1, 0, max_x);
      const int y0 = std::clamp(iy, 0, max_y), y1 = std::clamp(iy + 1, 0, max_y);
      const std::uint8_t* r0 = base + static_cast<std::size_t>(y0) * stride;
      const std::uint8_t* r1 = base + static_cast<std::size_t>(y1) * stride;
      p00 = r0 + x0 * C;
      p01 = r0 + x1 * C;
      p10 = r1 + x0 * C;
      p11 = r1 + x1 * C;
    } else {
      p00 = base + static_cast<std::size_t>(iy) * stride + ix * C;
      p01 = p00 + C;
      p10 = p00 + stride;
      p11 = p10 + C;
    }
    const std::uint32_t gx = kWeightOne - fx, gy = kWeightOne - fy;
    for (int c = 0; c < C; ++c) {
      const std::uint32_t top = p00[c] * gx + p01[c] * fx;
      const std::uint32_t bottom = p10[c] * gx + p11[c] * fx;
      out[c] = static_cast<std::uint8_t>((top * gy + bottom * fy + (1u << (2 * kWeightBits - 1))) >> (2 * kWeightBits));
    }
  }
}

template <int C>
void warp_triangle_rows(const Image& src, const Vec2 from[3], const Vec2 to[3], Image& dst, int row_begin,
                        int row_end) {
  const bool still = from[0] == to[0] && from[1] == to[1] && from[2] == to[2];
  if (still && src.width == dst.width && src.height == dst.height) {
    detail::rasterize_spans(to[0], to[1], to[2], dst.width, row_begin, row_end, [&](int y, int x0, int x1) {
      std::memcpy(dst.row(y) + x0 * C, src.row(y) + x0 * C, static_cast<std::size_t>(x1 - x0) * C);
    });
    return;
  }
  AffineMap m;
  if (!triangle_map(from, to, m)) return;

  // Covered centres lie in the snapped destination triangle, so their source positions
  // lie in its image under the map: that decides whether clamping can be skipped.
  double u_lo = HUGE_VAL, u_hi = -HUGE_VAL, v_lo = HUGE_VAL, v_hi = -HUGE_VAL;
  for (int k = 0; k < 3; ++k) {
    std::int64_t sx = 0, sy = 0;
    if (!detail::snap_coordinate(to[k].x, sx) || !detail::snap_coordinate(to[k].y, sy)) return;
    const double x = static_cast<double>(sx) / detail::kSubpixelOne, y = static_cast<double>(sy) / detail::kSubpixelOne;
    const double u = m.ux * x + m.uy * y + m.u0, v = m.vx * x + m.vy * y + m.v0;
    u_lo = std::min(u_lo, u), u_hi = std::max(u_hi, u), v_lo = std::min(v_lo, v), v_hi = std::max(v_hi, v);
  }
  // Positions far outside any image only come from (nearly) degenerate triangles; they
  // would overflow the fixed-point walk.
  constexpr double kFar = 1 << 28;
  if (!(u_lo > -kFar && u_hi < kFar && v_lo > -kFar && v_hi < kFar)) return;
  // Beyond the walk's rounding (2^-13 from kWeightRounding, 1e-5 of drift), so the
  // right and bottom neighbours of every sampled texel exist.
  constexpr double kMargin = 1e-3;
  const bool interior = u_lo >= kMargin && v_lo >= kMargin && u_hi <= src.width - 1 - kMargin &&
                        v_hi <= src.height - 1 - kMargin;

  const std::int64_t du = to_fixed(m.ux), dv = to_fixed(m.vx);
  detail::rasterize_spans(to[0], to[1], to[2], dst.width, row_begin, row_end, [&](int y, int x0, int x1) {
    const double px = x0 + 0.5, py = y + 0.5;
    const std::int64_t u = to_fixed(m.ux * px + m.uy * py + m.u0) + kWeightRounding;
    const std::int64_t v = to_fixed(m.vx * px + m.vy * py + m.v0) + kWeightRounding;
    std::uint8_t* out = dst.row(y) + x0 * C;
    if (interior)
      warp_span<C, false>(src, out, x1 - x0, u, v, du, dv);
    else
      warp_span<C, true>(src, out, x1 - x0, u, v, du, dv);
  });
}

template <int C>
void warp_rows(const Image& src, const std::vector<Vec2>& from, const std::vector<Vec2>& to,
               const std::vector<Triangle>& triangles, Image& dst, int row_begin, int row_end) {
  for (const Triangle& t : triangles) {
    const Vec2 f[3] = {from[t[0]], from[t[1]], from[t[2]]};
    const Vec2 d[3] = {to[t[0]], to[t[1]], to[t[2]]};
    warp_triangle_rows<C>(src, f, d, dst, row_begin, row_end);
  }
}

void warp_band(const Image& src, const std::vector<Vec2>& from, const std::vector<Vec2>& to,
               const std::vector<Triangle>& triangles, Image& dst, int row_begin, int row_end) {
  switch (src.channels) {
    case 1: return warp_rows<1>(src, from, to, triangles, dst, row_begin, row_end);
    case 2: return warp_rows<2>(src, from, to, triangles, dst, row_begin, row_end);
    case 3: return warp_rows<3>(src, from, to, triangles, dst, row_begin, row_end);
    case 4: return warp_rows<4>(src, from, to, triangles, dst, row_begin, row_end);
    default: assert(!"warp: channel count must be 1 to 4");
  }
}

}  // namespace

void warp_triangles(const Image& source, const std::vector<Vec2>& from, const std::vector<Vec2>& to,
                    const std::vector<Triangle>& triangles, Image& destination, const WarpOptions& options) {
  assert(from.size() == to.size());
  assert(destination.channels == source.channels && "warp: destination must have the source's channel count");
  assert(!source.empty() && !destination.empty());
  assert(&source != &destination && "warp: source and destination must be different images");
  for ([[maybe_unused]] const Triangle& t : triangles)
    assert(t[0] >= 0 && t[1] >= 0 && t[2] >= 0 && static_cast<std::size_t>(std::max({t[0], t[1], t[2]})) < from.size());

  int threads = options.threads;
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, std::max(1, destination.height / 16));  // bands of at least 16 rows
  if (threads == 1) {
    warp_band(source, from, to, triangles, destination, 0, destination.height);
    return;
  }
  // Horizontal bands: each thread rasterizes every triangle clipped to its rows, so no
  // two threads ever write the same pixel.
  std::vector<std::thread> workers;
  workers.reserve(static_cast<std::size_t>(threads - 1));
  const auto band_start = [&](int k) {
    return static_cast<int>(static_cast<long long>(destination.height) * k / threads);
  };
  for (int k = 1; k < threads; ++k)
    workers.emplace_back([&, k] { warp_band(source, from, to, triangles, destination, band_start(k), band_start(k + 1)); });
  warp_band(source, from, to, triangles, destination, 0, band_start(1));
  for (std::thread& w : workers) w.join();
}

Image warp_image(const Image& source, const std::vector<Vec2>& from, const std::vector<Vec2>& to,
                 const std::vector<Triangle>& triangles, const WarpOptions& options) {
  Image destination = source;
  warp_triangles(source, from, to, triangles, destination, options);
  return destination;
}

}  // namespace mien
