#pragma once
// The smooth warp's geometry, shared by its field (smooth_warp.cpp) and its dense mesh
// (smooth_mesh.cpp): the neutral face frame, the slit (its polyline and its
// double-layer potential H) and the support window.
// Internal to core/src.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mien/smooth_warp.h"

namespace mien::detail {

/// Pixels -> the neutral face's normalized coordinates (units of base, y up).
inline Vec2 to_face(const SmoothWarpRig& rig, Vec2 pixel) {
  const Vec2 d = pixel - rig.frame_origin;
  const double c = std::cos(rig.frame_theta), s = std::sin(rig.frame_theta);
  // eye axis (c, -s) and up axis (-s, -c) in pixels, as in face_frame.cpp
  return {(d.x * c - d.y * s) / rig.frame_base, (-d.x * s - d.y * c) / rig.frame_base};
}

inline Vec2 from_face(const SmoothWarpRig& rig, Vec2 n) {
  const double c = std::cos(rig.frame_theta), s = std::sin(rig.frame_theta);
  return rig.frame_origin + rig.frame_base * (n.x * Vec2{c, -s} + n.y * Vec2{-s, -c});
}

/// The slit's polyline at x (normalized), by linear interpolation between its points
/// (which are at even steps of x); nullopt-like NaN outside the slit's x range.
inline double slit_line_y(const SmoothWarpRig& rig, double x) {
  const std::vector<Vec2>& line = rig.slit_line;
  if (line.size() < 2 || !(x >= line.front().x && x <= line.back().x)) return std::nan("");
  const double step = (line.back().x - line.front().x) / static_cast<double>(line.size() - 1);
  const std::size_t k = std::min(line.size() - 2, static_cast<std::size_t>((x - line.front().x) / step));
  const double t = (x - line[k].x) / (line[k + 1].x - line[k].x);
  return line[k].y + t * (line[k + 1].y - line[k].y);
}

/// Side-labelled points this close to the slit (normalized units) take H from the
/// slit itself on their side: the inner lips of a closed or nearly closed mouth, the
/// slit's own vertex copies and the upper lip line.
inline constexpr double kSlitBand = 0.06;
/// How far above or below the slit a one-sided value is taken (normalized units).
inline constexpr double kSideOffset = 1e-7;

/// The slit's double-layer potential H at a point (normalized): the sum over the
/// slit's segments of (1/2 pi) * integral of density * d(angle subtended), with the
/// density linear along each segment (closed form: the angle term and a log term).
/// Harmonic off the slit; +density/2 just above it, -density/2 just below.
inline double slit_potential(const SmoothWarpRig& rig, Vec2 p, SlitSide side = SlitSide::none) {
  const std::vector<Vec2>& line = rig.slit_line;
  if (side != SlitSide::none) {
    const double on = slit_line_y(rig, p.x);
    if (std::isfinite(on) && std::abs(p.y - on) < kSlitBand)
      p.y = on + (side == SlitSide::upper ? kSideOffset : -kSideOffset);
  }
  double sum = 0.0;
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    const double s0 = rig.slit_density[k], s1 = rig.slit_density[k + 1];
    if (s0 == 0.0 && s1 == 0.0) continue;
    const Vec2 a = line[k] - p, b = line[k + 1] - p;
    const double r0 = glm::dot(a, a), r1 = glm::dot(b, b);
    if (r0 < 1e-24 || r1 < 1e-24) continue;  // only at a corner (density 0): the term vanishes
    const double theta = std::atan2(a.x * b.y - a.y * b.x, glm::dot(a, b));
    const Vec2 seg = line[k + 1] - line[k];
    const double len = std::sqrt(glm::dot(seg, seg));
    const Vec2 t = seg / len, n{-t.y, t.x};
    const double x = glm::dot(p - line[k], t), y = glm::dot(p - line[k], n);
    sum += s0 * theta + (s1 - s0) / len * (x * theta + 0.5 * y * std::log(r1 / r0));
  }
  return sum / (2.0 * std::numbers::pi);
}

/// The thin-plate spline kernel r^2 log r.
inline double tps_kernel(double r) { return r > 0.0 ? r * r * std::log(r) : 0.0; }

/// 0 -> 0, 1 -> 1 with zero first and second derivatives at both ends.
inline double smootherstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * t * (t * (6.0 * t - 15.0) + 10.0);
}

/// The support window at a point: 1 inside the inner ellipse, 0 beyond the grown one
/// and on the image border.
inline double support_window(const SmoothWarpRig& rig, Vec2 pixel, Vec2 n) {
  const double ex = (n.x - rig.window_centre.x) / rig.window_axes.x;
  const double ey = (n.y - rig.window_centre.y) / rig.window_axes.y;
  const double rho = std::sqrt(ex * ex + ey * ey);
  if (rho >= rig.window_growth) return 0.0;
  const double ring = rho <= 1.0 ? 1.0 : smootherstep((rig.window_growth - rho) / (rig.window_growth - 1.0));
  const double edge = std::min({pixel.x, rig.width - pixel.x, pixel.y, rig.height - pixel.y});
  if (edge <= 0.0) return 0.0;
  return ring * (edge >= rig.border_margin_px ? 1.0 : smootherstep(edge / rig.border_margin_px));
}

/// Fills rig.vertex_side, slit_upper/lower, strip_triangles and `mesh` (smooth_mesh.cpp).
void build_dense_mesh(SmoothWarpRig& rig, Mesh& mesh);

}  // namespace mien::detail
