#include "mien/point_checks.h"

#include <algorithm>
#include <cmath>

#include "mien/error.h"
#include "mien/schema.h"

namespace mien {

void check_points_fit(const Shape& points, const Image& image, const std::string& points_path,
                      double margin_fraction) {
  check_points_fit(points, image.width, image.height, points_path, margin_fraction);
}

void check_points_fit(const Shape& points, int width, int height, const std::string& points_path,
                      double margin_fraction) {
  const double margin = margin_fraction * std::max(width, height);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2 p = points[i];
    if (!(p.x >= -margin && p.y >= -margin && p.x <= width + margin && p.y <= height + margin))
      throw FileError(points_path, "point " + std::to_string(i) + " (" + std::to_string(p.x) + ", " +
                                       std::to_string(p.y) + ") lies outside the " +
                                       std::to_string(width) + "x" + std::to_string(height) +
                                       " image: is this the annotation of another photo?");
  }
}

namespace {

// A closed mouth puts the inner lip points on one line, and an annotator (or dlib) may
// click the upper and lower inner lip on the same pixel: the face mesh separates such
// points for its triangulation and the rig gives both lips the same neutral point
// (mesh.h, synthesis.h), so they are a face, not a torn mesh.
bool may_touch(const Shape& points, std::size_t i, std::size_t j) {
  const Schema& schema = Schema::fcp30();
  if (points.size() != schema.size()) return false;
  const auto inner_lip = [&](std::size_t k) { return schema.point(k).name.rfind("lip.inner.", 0) == 0; };
  return inner_lip(i) && inner_lip(j);
}

}  // namespace

void check_distinct_points(const Shape& points, const std::string& points_path) {
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j)
      if (std::abs(points[i].x - points[j].x) < 1e-6 && std::abs(points[i].y - points[j].y) < 1e-6 &&
          !may_touch(points, i, j))
        throw FileError(points_path, "points " + std::to_string(i) + " and " + std::to_string(j) +
                                         " coincide: a mesh over them would tear the image");
}

}  // namespace mien
