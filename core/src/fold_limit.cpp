// The fold limiter (fold_limit.h): each schema group's motion scaled down by bisection
// until the face mesh keeps every triangle turned the right way.

#include "mien/fold_limit.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "mien/schema.h"

namespace mien {
namespace {

/// Rounding room for triangles flat in the neutral: the two touching lips are moved by
/// displacements computed separately, so "still touching" can come out a hair negative.
double flat_tolerance(const Mesh& mesh) {
  double extent = 1.0;
  for (const Vec2& v : mesh.vertices) extent = std::max({extent, std::abs(v.x), std::abs(v.y)});
  return 1e-9 * extent * extent;
}

bool keeps(const Mesh& mesh, const std::vector<Triangle>& triangles, const std::vector<Vec2>& moved,
           double tolerance) {
  for (const Triangle& t : triangles) {
    const double before = signed_area(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
    const double after = signed_area(moved[t[0]], moved[t[1]], moved[t[2]]);
    if (before == 0.0) {
      if (after < -tolerance) return false;
    } else if (after * (before > 0 ? 1.0 : -1.0) < kKeptArea * std::abs(before)) {
      return false;
    }
  }
  return true;
}

/// neutral + s * (target - neutral) for the points in `group`, the rest from `points`.
Shape scaled(const Shape& points, const Shape& neutral, const Shape& target, const std::vector<int>& group, double s) {
  Shape out = points;
  for (int i : group) {
    const auto k = static_cast<std::size_t>(i);
    out[k] = s == 1.0 ? target[k] : neutral[k] + s * (target[k] - neutral[k]);
  }
  return out;
}

}  // namespace

bool keeps_triangles(const Mesh& mesh, const Shape& /*neutral: the mesh holds it*/, const Shape& points) {
  return keeps(mesh, mesh.triangles, moved_vertices(mesh, points), flat_tolerance(mesh));
}

Shape limit_folds(const Mesh& mesh, const Shape& neutral, const Shape& synthesized) {
  return limit_folds(mesh, neutral, synthesized, {}, {0.0, 1.0});
}

Shape limit_folds(const Mesh& mesh, const Shape& neutral, const Shape& synthesized,
                  const std::vector<DerivedPoint>& derived, Vec2 down) {
  const Schema& schema = Schema::fcp30();
  if (synthesized.size() != schema.size() || neutral.size() != schema.size() ||
      mesh.landmark_count != schema.size() || mesh.derived_count != derived.size())
    return synthesized;
  const double tolerance = flat_tolerance(mesh);
  auto ok = [&](const std::vector<Triangle>& triangles, const Shape& p) {
    if (derived.empty()) return keeps(mesh, triangles, moved_vertices(mesh, p), tolerance);
    return keeps(mesh, triangles, moved_vertices(mesh, p, move_derived_points(derived, neutral, p, down)), tolerance);
  };
  if (ok(mesh.triangles, synthesized)) return synthesized;
  // Each group alone (the others at the neutral), judged on the triangles that touch
  // it: the largest s in [0, 1] by bisection (s = 0 is the neutral, which keeps them
  // all). Then, for triangles shared by two groups, one common factor on all of them.
  // Both steps always run, so the result changes continuously with the model's shape.
  const std::vector<std::string> names = {"mouth", "eyes", "brows"};
  std::vector<std::vector<int>> groups;
  std::vector<double> scale;
  auto largest = [&](const std::vector<Triangle>& triangles, auto&& shape_at) {
    if (ok(triangles, shape_at(1.0))) return 1.0;
    double lo = 0.0, hi = 1.0;
    while (hi - lo > 1e-4) {
      const double mid = 0.5 * (lo + hi);
      (ok(triangles, shape_at(mid)) ? lo : hi) = mid;
    }
    return lo;
  };
  for (const std::string& name : names) {
    const std::vector<int> group = schema.group(name);
    std::vector<Triangle> touching;
    for (const Triangle& t : mesh.triangles)
      for (int v : t)
        if (std::find(group.begin(), group.end(), v) != group.end()) {
          touching.push_back(t);
          break;
        }
    scale.push_back(largest(touching, [&](double s) { return scaled(neutral, neutral, synthesized, group, s); }));
    groups.push_back(group);
  }
  auto combined = [&](double lambda) {
    Shape out = neutral;
    for (std::size_t g = 0; g < groups.size(); ++g) out = scaled(out, neutral, synthesized, groups[g], lambda * scale[g]);
    return out;
  };
  return combined(largest(mesh.triangles, combined));
}

}  // namespace mien
