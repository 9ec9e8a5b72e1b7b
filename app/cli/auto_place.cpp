#include "cli/auto_place.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cli/args.h"
#include "detect/face_placement.h"
#include "mien/error.h"

namespace mien::cli {

AutoPlacement place_fcps(const Image& image, const std::string& image_path, std::optional<int> face_index) {
  return detect::place_face(image, image_path, face_index);
}

std::optional<int> face_index_option(const ArgParser& parser) {
  if (!parser.has("face-index")) return std::nullopt;
  const int k = parser.int_value("face-index", 0);
  if (k < 0) throw UsageError("--face-index: expected 0 or more (0 = the largest face)");
  return k;
}

std::string describe_placement(const AutoPlacement& p, const std::string& image_path) {
  char text[256];
  std::snprintf(text, sizeof text, "face %d of %d, box %.0f,%.0f-%.0f,%.0f, confidence %.2f", p.face_index + 1,
                p.faces_found, p.left, p.top, p.right, p.bottom, p.score);
  return "placed the 30 FCPs automatically (dlib) on " + image_path + ": " + text;
}

}  // namespace mien::cli
