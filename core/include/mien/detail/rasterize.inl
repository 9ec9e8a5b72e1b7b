#pragma once
// Scan conversion of one triangle under GL's rules (included by warp.h).
//
// Vertices are snapped to 1/256 pixel (8 sub-pixel bits, as llvmpipe does), and every
// inside test is then exact integer arithmetic: a pixel centre (i+.5, j+.5) is covered
// when it lies strictly inside all three edges, or exactly on an edge that is a top
// or a left edge. In image space (y down):
//  - a top edge is horizontal with the triangle below it;
//  - a left edge is not horizontal and has the triangle on its right.
// So two triangles sharing an edge never both cover a centre on it, and never both
// miss it. The rule is independent of the vertex order (either winding works).
//
// Instead of testing every pixel of the bounding box, each row's span is found from
// the edges: a left edge gives the first covered column, a right edge the last, both
// by exact integer division carried from row to row (a DDA on quotient and remainder).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace mien {
namespace detail {

inline constexpr int kSubpixelBits = 8;
inline constexpr std::int64_t kSubpixelOne = std::int64_t{1} << kSubpixelBits;
/// Vertices beyond this many pixels from the origin are not rasterized (keeps every
/// product of the integer edge equations far inside 64 bits).
inline constexpr double kMaxRasterCoordinate = 1 << 20;

/// std::llround, inline (the library call was a tenth of a dense mesh's warp): rounds
/// half away from zero, exactly, for |v| < 2^52 (the difference v - trunc(v) is exact).
inline std::int64_t round_half_away(double v) {
  const auto t = static_cast<std::int64_t>(v);  // truncates toward zero
  const double fraction = v - static_cast<double>(t);
  return t + (fraction >= 0.5) - (fraction <= -0.5);
}

/// Rounds a pixel coordinate to the sub-pixel grid; false when it is unusable.
inline bool snap_coordinate(double v, std::int64_t& out) {
  if (!(std::abs(v) <= kMaxRasterCoordinate)) return false;  // also rejects NaN
  out = round_half_away(v * static_cast<double>(kSubpixelOne));
  return true;
}

/// A triangle's vertices on the sub-pixel grid (rasterize_spans' input); false when a
/// coordinate is unusable.
struct SnappedTriangle {
  std::int64_t x[3], y[3];
};
inline bool snap_triangle(Vec2 a, Vec2 b, Vec2 c, SnappedTriangle& t) {
  return snap_coordinate(a.x, t.x[0]) && snap_coordinate(a.y, t.y[0]) && snap_coordinate(b.x, t.x[1]) &&
         snap_coordinate(b.y, t.y[1]) && snap_coordinate(c.x, t.x[2]) && snap_coordinate(c.y, t.y[2]);
}

/// floor(n / d) for d > 0. A 64-bit integer division costs tens of cycles and a
/// triangle needs six of them, which dominated small triangles (a dense mesh has
/// thousands of 12-pixel ones): where both fit a double's mantissa the quotient comes
/// from a double division (within one of the truth) and is corrected exactly.
inline std::int64_t floor_div(std::int64_t n, std::int64_t d) {  // d > 0
  constexpr std::int64_t kExact = std::int64_t{1} << 52;
  std::int64_t q;
  if (n > -kExact && n < kExact && d < kExact) {
    q = static_cast<std::int64_t>(static_cast<double>(n) / static_cast<double>(d));
    std::int64_t r = n - q * d;
    while (r < 0) --q, r += d;
    while (r >= d) ++q, r -= d;
    return q;
  }
  q = n / d;
  if (n % d != 0 && n < 0) --q;
  return q;
}

/// floor(n(j) / d) for a numerator that grows by `step` each row, without dividing
/// per row: n = q*d + r with 0 <= r < d.
struct RowDivider {
  std::int64_t q = 0, r = 0, d = 1, step_q = 0, step_r = 0;
  void init(std::int64_t n, std::int64_t divisor, std::int64_t step) {
    d = divisor;
    q = floor_div(n, d);
    r = n - q * d;
    step_q = floor_div(step, d);
    step_r = step - step_q * d;
  }
  void next() {
    q += step_q;
    r += step_r;
    if (r >= d) {
      r -= d;
      ++q;
    }
  }
};

/// Calls span(y, x_begin, x_end) for every row y in [row_begin, row_end) the triangle
/// covers, with [x_begin, x_end) the covered columns, clipped to [0, width).
/// Vertices on the sub-pixel grid (snap_triangle). Degenerate triangles cover nothing.
template <class Span>
void rasterize_snapped_spans(const SnappedTriangle& snapped, int width, int row_begin, int row_end, Span&& span) {
  std::int64_t x[3] = {snapped.x[0], snapped.x[1], snapped.x[2]};
  std::int64_t y[3] = {snapped.y[0], snapped.y[1], snapped.y[2]};
  // Twice the area, positive for counter-clockwise on screen (y down).
  const std::int64_t area2 = (y[1] - y[0]) * (x[2] - x[0]) - (x[1] - x[0]) * (y[2] - y[0]);
  if (area2 == 0) return;
  if (area2 < 0) {
    std::swap(x[1], x[2]);
    std::swap(y[1], y[2]);
  }
  constexpr std::int64_t half = kSubpixelOne / 2;  // pixel centre offset
  const std::int64_t y_min = std::min({y[0], y[1], y[2]});
  const std::int64_t y_max = std::max({y[0], y[1], y[2]});
  // Rows whose centre 256*j + 128 lies in [y_min, y_max].
  const std::int64_t first_row = std::max<std::int64_t>(-floor_div(-(y_min - half), kSubpixelOne), row_begin);
  std::int64_t last_row = std::min<std::int64_t>(floor_div(y_max - half, kSubpixelOne), row_end - 1);

  // Edge P -> Q: E(X, Y) = dy*(X - Px) - dx*(Y - Py) >= bias (0 for a top or left
  // edge, else 1) at X = 256 i + 128, Y = 256 j + 128. For a fixed row this reads
  // 256 dy * i + K >= 0, K = dy*(128 - Px) - dx*(Y - Py) - bias.
  std::int64_t dx[3], dy[3], bias[3];
  for (int e = 0; e < 3; ++e) {
    const int f = (e + 1) % 3;
    dx[e] = x[f] - x[e];
    dy[e] = y[f] - y[e];
    bias[e] = (dy[e] > 0 || (dy[e] == 0 && dx[e] < 0)) ? 0 : 1;
    // A horizontal edge that is not a top edge is the bottom of the triangle: a row of
    // centres exactly on it belongs to the triangle below, not to this one.
    if (dy[e] == 0 && bias[e] == 1 && kSubpixelOne * last_row + half == y[e]) --last_row;
  }
  if (first_row > last_row || width <= 0) return;

  RowDivider lower[3], upper[3];
  int lower_count = 0, upper_count = 0;
  const std::int64_t y_first = kSubpixelOne * first_row + half;
  for (int e = 0; e < 3; ++e) {
    const std::int64_t k = dy[e] * (half - x[e]) - dx[e] * (y_first - y[e]) - bias[e];
    const std::int64_t k_step = -dx[e] * kSubpixelOne;
    if (dy[e] > 0)  // left edge: i >= ceil(-K / (256 dy)) = -floor(K / (256 dy))
      lower[lower_count++].init(k, kSubpixelOne * dy[e], k_step);
    else if (dy[e] < 0)  // right edge: i <= floor(K / (256 |dy|))
      upper[upper_count++].init(k, -kSubpixelOne * dy[e], k_step);
  }
  for (std::int64_t j = first_row; j <= last_row; ++j) {
    std::int64_t begin = 0, end = width;  // [begin, end)
    for (int e = 0; e < lower_count; ++e) {
      begin = std::max(begin, -lower[e].q);
      lower[e].next();
    }
    for (int e = 0; e < upper_count; ++e) {
      end = std::min(end, upper[e].q + 1);
      upper[e].next();
    }
    if (begin < end) span(static_cast<int>(j), static_cast<int>(begin), static_cast<int>(end));
  }
}

/// The same from pixel coordinates (snapped here).
template <class Span>
void rasterize_spans(Vec2 a, Vec2 b, Vec2 c, int width, int row_begin, int row_end, Span&& span) {
  SnappedTriangle snapped;
  if (snap_triangle(a, b, c, snapped)) rasterize_snapped_spans(snapped, width, row_begin, row_end, span);
}

}  // namespace detail

template <class Visit>
void rasterize_triangle(Vec2 a, Vec2 b, Vec2 c, int width, int height, Visit&& visit) {
  detail::rasterize_spans(a, b, c, width, 0, height, [&](int y, int x_begin, int x_end) {
    for (int x = x_begin; x < x_end; ++x) visit(x, y);
  });
}

}  // namespace mien
