// dlib implementation of landmark_detector.h (compiled only where dlib is found).
#include <algorithm>
#include <cstdlib>
#include <mutex>

#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>

#include "detect/landmark_detector.h"
#include "mien/annotation.h"
#include "mien/error.h"

namespace mien::detect {

std::filesystem::path shape_model_path() {
  if (const char* env = std::getenv("MIEN_DLIB_MODEL")) return env;
  return "/usr/share/dlib/shape_predictor_68_face_landmarks.dat";
}

bool detection_available() { return std::filesystem::exists(shape_model_path()); }

namespace {

// Loading the 95 MB model takes about a second: do it once per process.
struct Models {
  dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();
  dlib::shape_predictor predictor;
};

Models& models() {
  static std::once_flag once;
  static Models m;
  std::call_once(once, [] {
    const auto path = shape_model_path();
    if (!std::filesystem::exists(path))
      throw FileError(path.string(), "dlib's 68-point shape model is missing (Debian package libdlib-data)");
    dlib::deserialize(path.string()) >> m.predictor;
  });
  return m;
}

dlib::array2d<unsigned char> to_grey(const Image& image) {
  dlib::array2d<unsigned char> grey(image.height, image.width);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      if (image.channels < 3) {
        grey[y][x] = image.at(x, y, 0);
      } else {  // Rec. 601 luma, as dlib's own assign_image does
        const double l = 0.299 * image.at(x, y, 0) + 0.587 * image.at(x, y, 1) + 0.114 * image.at(x, y, 2);
        grey[y][x] = static_cast<unsigned char>(std::clamp(l + 0.5, 0.0, 255.0));
      }
    }
  return grey;
}

}  // namespace

std::vector<DetectedFace> detect_faces(const Image& image) {
  if (image.empty()) throw DataError("face detection: the image is empty");
  Models& m = models();
  const auto grey = to_grey(image);
  // dlib's detector keeps scratch state in the object (its scanner is mutable), so
  // concurrent calls (mien batch's workers) must take turns.
  static std::mutex detector_lock;
  std::lock_guard lock(detector_lock);
  std::vector<dlib::rect_detection> dets;
  m.detector(grey, dets, 0.0);
  std::vector<DetectedFace> faces;
  for (const auto& d : dets) {
    const auto shape = m.predictor(grey, d.rect);
    DetectedFace f;
    // dlib puts pixel centres at integers; mien at +0.5 (core/include/mien/types.h): convert here, once.
    for (unsigned i = 0; i < shape.num_parts(); ++i)
      f.ibug68.push_back({static_cast<double>(shape.part(i).x()) + 0.5, static_cast<double>(shape.part(i).y()) + 0.5});
    f.fcp30 = map_to_fcp30(f.ibug68, PointLayout::ibug68);
    f.left = static_cast<double>(d.rect.left());
    f.top = static_cast<double>(d.rect.top());
    f.right = static_cast<double>(d.rect.right() + 1);
    f.bottom = static_cast<double>(d.rect.bottom() + 1);
    f.score = d.detection_confidence;
    faces.push_back(std::move(f));
  }
  std::sort(faces.begin(), faces.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  return faces;
}

}  // namespace mien::detect
