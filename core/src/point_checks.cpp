#include "mien/point_checks.h"

#include <algorithm>
#include <cmath>

#include "mien/error.h"

namespace mien {

void check_points_fit(const Shape& points, const Image& image, const std::string& points_path,
                      double margin_fraction) {
  const double margin = margin_fraction * std::max(image.width, image.height);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2 p = points[i];
    if (!(p.x >= -margin && p.y >= -margin && p.x <= image.width + margin && p.y <= image.height + margin))
      throw FileError(points_path, "point " + std::to_string(i) + " (" + std::to_string(p.x) + ", " +
                                       std::to_string(p.y) + ") lies outside the " +
                                       std::to_string(image.width) + "x" + std::to_string(image.height) +
                                       " image: is this the annotation of another photo?");
  }
}

void check_distinct_points(const Shape& points, const std::string& points_path) {
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j)
      if (std::abs(points[i].x - points[j].x) < 1e-6 && std::abs(points[i].y - points[j].y) < 1e-6)
        throw FileError(points_path, "points " + std::to_string(i) + " and " + std::to_string(j) +
                                         " coincide: a mesh over them would tear the image");
}

}  // namespace mien
