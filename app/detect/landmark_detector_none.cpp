// Stand-in for landmark_detector.h where mien was built without dlib.
#include "detect/landmark_detector.h"
#include "mien/error.h"

namespace mien::detect {

std::filesystem::path shape_model_path() { return {}; }
bool detection_available() { return false; }
std::vector<DetectedFace> detect_faces(const Image&) {
  throw Error("automatic landmarks are not available: mien was built without dlib "
              "(install libdlib-dev and libdlib-data, then rebuild)");
}

}  // namespace mien::detect
