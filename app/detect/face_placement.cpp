#include "detect/face_placement.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "detect/landmark_detector.h"
#include "mien/error.h"

namespace mien::detect {

namespace {
double area(const DetectedFace& f) { return (f.right - f.left) * (f.bottom - f.top); }
}  // namespace

FacePlacement place_face(const Image& image, const std::string& image_path, std::optional<int> face_index) {
  if (!detection_available())
    throw Error(image_path + ": no FCPs given (--fcp) and automatic landmarks are not available in this build "
                             "(needs libdlib-dev and libdlib-data)");
  auto faces = detect_faces(image);
  if (faces.empty())
    throw FileError(image_path, "no face found by the automatic landmarks (dlib); give the face's FCPs with --fcp");
  // Numbered by size, largest first: the order a person reading the photo would expect.
  std::stable_sort(faces.begin(), faces.end(), [](const auto& a, const auto& b) { return area(a) > area(b); });
  const int found = static_cast<int>(faces.size());
  if (!face_index && found > 1) {
    std::string sizes;
    for (int i = 0; i < found; ++i) {
      const auto& f = faces[static_cast<std::size_t>(i)];
      char item[96];
      std::snprintf(item, sizeof item, "%s%d: %.0fx%.0f px at %.0f,%.0f", i ? "; " : "", i, f.right - f.left,
                    f.bottom - f.top, f.left, f.top);
      sizes += item;
    }
    throw FileError(image_path, std::to_string(found) + " faces found (" + sizes +
                                    "): pick one with --face-index K (0 = the largest)");
  }
  const int index = face_index.value_or(0);
  if (index >= found)
    throw FileError(image_path, "--face-index " + std::to_string(index) + ": only " + std::to_string(found) +
                                    " face(s) found (indices 0 to " + std::to_string(found - 1) + ")");
  const auto& f = faces[static_cast<std::size_t>(index)];
  FacePlacement out;
  out.fcp30 = f.fcp30;
  // dlib puts the inner lips of a closed mouth on the same pixel; coincident points
  // would collapse a mesh triangle (check_distinct_points refuses them). Parting each
  // such pair by half a pixel, the lower-index point (the upper inner lip in FCP30)
  // up, keeps the closed mouth closed to the eye and the mesh valid.
  for (std::size_t i = 0; i < out.fcp30.size(); ++i)
    for (std::size_t j = i + 1; j < out.fcp30.size(); ++j)
      if (std::abs(out.fcp30[i].x - out.fcp30[j].x) < 1e-6 && std::abs(out.fcp30[i].y - out.fcp30[j].y) < 1e-6) {
        out.fcp30[i].y -= 0.25;
        out.fcp30[j].y += 0.25;
      }
  out.ibug68 = f.ibug68;
  out.face_index = index;
  out.faces_found = found;
  out.left = f.left, out.top = f.top, out.right = f.right, out.bottom = f.bottom;
  out.score = f.score;
  return out;
}

}  // namespace mien::detect
