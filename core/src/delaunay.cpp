// Bowyer-Watson Delaunay triangulation with "ghost" triangles.
//
// Instead of a finite super-triangle (whose vertices can leave the convex hull
// incomplete when hull points are collinear, as the image-border anchors are), every
// hull edge carries a ghost triangle (a, b, infinity). A ghost's "circumcircle" is the
// open half-plane outside its edge plus the open edge itself, so a point inserted on a
// hull edge or outside the hull is handled by the same cavity rule as any other.
// The cavity is grown by a breadth-first search from a triangle that contains the
// point, which keeps it connected even when rounding makes an in-circle test wrong.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <string>
#include <unordered_map>

#include "mien/error.h"
#include "mien/mesh.h"

namespace mien {
namespace {

constexpr int kGhost = -1;  // the vertex at infinity

/// Twice the signed area, positive for counter-clockwise on screen (y down); the same
/// sign convention as signed_area().
double orient(Vec2 a, Vec2 b, Vec2 c) {
  return (b.y - a.y) * (c.x - a.x) - (b.x - a.x) * (c.y - a.y);
}

/// True when d is strictly inside the circumcircle of the positively oriented a, b, c.
bool in_circumcircle(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double adx = a.x - d.x, ady = a.y - d.y;
  const double bdx = b.x - d.x, bdy = b.y - d.y;
  const double cdx = c.x - d.x, cdy = c.y - d.y;
  const double det = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
                     (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                     (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
  // The textbook determinant is positive for "inside" with y-up counter-clockwise
  // triangles; ours are counter-clockwise with y down, which flips its sign.
  return det < 0.0;
}

/// True when p lies strictly between a and b on the (already known) line through them.
bool strictly_between(Vec2 a, Vec2 b, Vec2 p) {
  const double t = (p.x - a.x) * (b.x - a.x) + (p.y - a.y) * (b.y - a.y);
  const double len2 = (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y);
  return t > 0.0 && t < len2;
}

class Triangulator {
 public:
  explicit Triangulator(const std::vector<Vec2>& points) : points_(points) {}

  std::vector<Triangle> run() {
    const int n = static_cast<int>(points_.size());
    if (n < 3) throw DataError("Delaunay triangulation needs at least 3 points, got " + std::to_string(n));
    // The first triangle: points 0, 1 and the first point not collinear with them.
    int third = -1;
    for (int k = 2; k < n && third < 0; ++k)
      if (orient(points_[0], points_[1], points_[k]) != 0.0) third = k;
    if (third < 0) throw DataError("Delaunay triangulation: all " + std::to_string(n) + " points are collinear");
    Triangle first{0, 1, third};
    if (orient(points_[0], points_[1], points_[third]) < 0.0) std::swap(first[1], first[2]);
    add(first);
    for (int e = 0; e < 3; ++e) add({first[(e + 1) % 3], first[e], kGhost});
    for (int k = 2; k < n; ++k)
      if (k != third) insert(k);

    std::vector<Triangle> out;
    for (std::size_t t = 0; t < tris_.size(); ++t)
      if (alive_[t] && !is_ghost(tris_[t])) out.push_back(tris_[t]);
    return out;
  }

 private:
  static bool is_ghost(const Triangle& t) { return t[0] == kGhost || t[1] == kGhost || t[2] == kGhost; }

  static std::uint64_t edge_key(int from, int to) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(from)) << 32) |
           static_cast<std::uint32_t>(to);
  }

  int add(const Triangle& t) {
    const int id = static_cast<int>(tris_.size());
    tris_.push_back(t);
    alive_.push_back(true);
    for (int e = 0; e < 3; ++e) edges_[edge_key(t[e], t[(e + 1) % 3])] = id;
    return id;
  }

  void remove(int id) {
    alive_[id] = false;
    const Triangle& t = tris_[id];
    for (int e = 0; e < 3; ++e) edges_.erase(edge_key(t[e], t[(e + 1) % 3]));
  }

  /// A ghost stored as (a, b, ghost) in some rotation; returns its hull edge a -> b,
  /// oriented so that the real triangle across it is on its negative side.
  static std::pair<int, int> ghost_edge(const Triangle& t) {
    for (int e = 0; e < 3; ++e)
      if (t[(e + 2) % 3] == kGhost) return {t[e], t[(e + 1) % 3]};
    return {-1, -1};
  }

  /// Bowyer-Watson's cavity test, with the ghost rule for hull edges.
  bool in_cavity(const Triangle& t, Vec2 p) const {
    if (is_ghost(t)) {
      const auto [a, b] = ghost_edge(t);
      const double o = orient(points_[a], points_[b], p);
      return o > 0.0 || (o == 0.0 && strictly_between(points_[a], points_[b], p));
    }
    return in_circumcircle(points_[t[0]], points_[t[1]], points_[t[2]], p);
  }

  /// A live triangle that contains p (real: inside or on its boundary; else a ghost
  /// whose open half-plane holds p).
  int containing(Vec2 p) const {
    int ghost = -1;
    for (std::size_t id = 0; id < tris_.size(); ++id) {
      if (!alive_[id]) continue;
      const Triangle& t = tris_[id];
      if (is_ghost(t)) {
        if (ghost < 0 && in_cavity(t, p)) ghost = static_cast<int>(id);
        continue;
      }
      if (orient(points_[t[0]], points_[t[1]], p) >= 0.0 && orient(points_[t[1]], points_[t[2]], p) >= 0.0 &&
          orient(points_[t[2]], points_[t[0]], p) >= 0.0)
        return static_cast<int>(id);
    }
    return ghost;
  }

  void insert(int k) {
    const Vec2 p = points_[k];
    const int start = containing(p);
    if (start < 0)
      throw DataError("Delaunay triangulation: point " + std::to_string(k) + " could not be located");

    // Breadth-first search over the triangles whose circumcircle holds p.
    std::vector<int> cavity{start};
    std::vector<char> in_set(tris_.size(), 0);
    in_set[start] = 1;
    for (std::size_t q = 0; q < cavity.size(); ++q) {
      const Triangle t = tris_[cavity[q]];
      for (int e = 0; e < 3; ++e) {
        const auto it = edges_.find(edge_key(t[(e + 1) % 3], t[e]));
        if (it == edges_.end()) continue;
        const int nb = it->second;
        if (in_set[nb] || !in_cavity(tris_[nb], p)) continue;
        in_set[nb] = 1;
        cavity.push_back(nb);
      }
    }

    // The cavity's boundary: edges whose twin is not in the cavity.
    std::vector<std::pair<int, int>> boundary;
    for (int id : cavity) {
      const Triangle& t = tris_[id];
      for (int e = 0; e < 3; ++e) {
        const auto it = edges_.find(edge_key(t[(e + 1) % 3], t[e]));
        if (it != edges_.end() && in_set[it->second]) continue;
        boundary.emplace_back(t[e], t[(e + 1) % 3]);
      }
    }
    for (int id : cavity) remove(id);
    for (const auto& [a, b] : boundary) {
      if (a != kGhost && b != kGhost) {
        const double o = orient(points_[a], points_[b], p);
        // p on a hull edge: the ghost beyond it joined the cavity and supplies the two
        // new hull edges, so the flat triangle (a, b, p) is simply not made.
        if (o == 0.0) continue;
        if (o < 0.0)
          throw DataError("Delaunay triangulation: inserting point " + std::to_string(k) +
                          " made an inverted triangle (points too close to resolve)");
      }
      add({a, b, k});
    }
  }

  const std::vector<Vec2>& points_;
  std::vector<Triangle> tris_;
  std::vector<bool> alive_;
  std::unordered_map<std::uint64_t, int> edges_;  // directed edge -> triangle owning it
};

}  // namespace

std::vector<Triangle> delaunay_triangulation(const std::vector<Vec2>& points) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!std::isfinite(points[i].x) || !std::isfinite(points[i].y))
      throw DataError("Delaunay triangulation: point " + std::to_string(i) + " has a non-finite coordinate");
    for (std::size_t j = 0; j < i; ++j)
      if (points[i] == points[j])
        throw DataError("Delaunay triangulation: points " + std::to_string(j) + " and " + std::to_string(i) +
                        " coincide");
  }
  return Triangulator(points).run();
}

}  // namespace mien
