// See mesh_constraints.h. Why: Delaunay joins nearly collinear points however their
// circles fall, so across a closed mouth it makes triangles from the upper lip to the
// lower one; when the lips part, such a triangle shears the lip into a visible step.
// Keeping the lip lines as edges lets each lip move as one piece.
#include "mesh_constraints.h"

#include <algorithm>

namespace mien::detail {
namespace {

double orient(Vec2 a, Vec2 b, Vec2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

/// Segments p-q and r-s cross at a point interior to both.
bool properly_cross(Vec2 p, Vec2 q, Vec2 r, Vec2 s) {
  const double d1 = orient(p, q, r), d2 = orient(p, q, s);
  const double d3 = orient(r, s, p), d4 = orient(r, s, q);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}


/// Same winding as `like` (the sign of orient), swapping two vertices if needed.
Triangle oriented(const std::vector<Vec2>& p, Triangle t, double like) {
  const double o = orient(p[static_cast<std::size_t>(t[0])], p[static_cast<std::size_t>(t[1])], p[static_cast<std::size_t>(t[2])]);
  if ((o > 0) != (like > 0)) std::swap(t[1], t[2]);
  return t;
}

/// One flip of an edge crossing u-w whose quadrilateral is convex; false when none.
bool flip_one_crossing(const std::vector<Vec2>& p, std::vector<Triangle>& tris, int u, int w) {
  const Vec2 pu = p[static_cast<std::size_t>(u)], pw = p[static_cast<std::size_t>(w)];
  for (std::size_t i = 0; i < tris.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const int a = tris[i][static_cast<std::size_t>(k)], b = tris[i][static_cast<std::size_t>((k + 1) % 3)];
      const int c = tris[i][static_cast<std::size_t>((k + 2) % 3)];
      const Vec2 pa = p[static_cast<std::size_t>(a)], pb = p[static_cast<std::size_t>(b)];
      if (!properly_cross(pa, pb, pu, pw)) continue;
      for (std::size_t j = 0; j < tris.size(); ++j) {
        if (j == i) continue;
        const Triangle& t = tris[j];
        const bool shares = std::count(t.begin(), t.end(), a) && std::count(t.begin(), t.end(), b);
        if (!shares) continue;
        int d = -1;
        for (int v : t)
          if (v != a && v != b) d = v;
        const Vec2 pc = p[static_cast<std::size_t>(c)], pd = p[static_cast<std::size_t>(d)];
        if (!properly_cross(pc, pd, pa, pb)) break;  // not convex: try another crossing edge
        const double like = orient(p[static_cast<std::size_t>(tris[i][0])], p[static_cast<std::size_t>(tris[i][1])],
                                   p[static_cast<std::size_t>(tris[i][2])]);
        tris[i] = oriented(p, {c, a, d}, like);
        tris[j] = oriented(p, {c, d, b}, like);
        return true;
      }
    }
  return false;
}

}  // namespace

bool has_edge(const std::vector<Triangle>& tris, int u, int w) {
  for (const Triangle& t : tris)
    for (int k = 0; k < 3; ++k) {
      const int a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      if ((a == u && b == w) || (a == w && b == u)) return true;
    }
  return false;
}

void recover_edges(const std::vector<Vec2>& points, std::vector<Triangle>& triangles,
                   const std::vector<std::pair<int, int>>& edges) {
  for (const auto& [u, w] : edges) {
    if (static_cast<std::size_t>(std::max(u, w)) >= points.size()) continue;
    // Each flip removes one crossing with u-w; a triangulation of n points has fewer
    // than 3n edges, which bounds the loop.
    for (std::size_t guard = 0; guard < 3 * points.size() && !has_edge(triangles, u, w); ++guard)
      if (!flip_one_crossing(points, triangles, u, w)) break;
  }
}

}  // namespace mien::detail
