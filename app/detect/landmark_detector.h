#pragma once
// Automatic landmarks (the paper's "future work"): dlib's HOG face detector and its
// 68-point shape predictor (Debian: libdlib-dev + libdlib-data), mapped to FCP30
// through the schema's iBUG-68 table. Optional: built where dlib is installed; elsewhere
// detection_available() is false and detect_fcp30 throws a clear Error.

#include <filesystem>
#include <vector>

#include "mien/image.h"
#include "mien/types.h"

namespace mien::detect {

struct DetectedFace {
  Shape ibug68;        ///< pixels (mien convention: centres at +0.5)
  Shape fcp30;         ///< pixels, schema order
  double left = 0, top = 0, right = 0, bottom = 0;  ///< detector box, pixels
  double score = 0;    ///< detector confidence
};

/// True when mien was built with dlib and the shape model file exists.
bool detection_available();

/// Where the 68-point model is looked for (MIEN_DLIB_MODEL, then Debian's path).
std::filesystem::path shape_model_path();

/// All faces found, best first. Error when detection is unavailable. Safe to call from
/// several threads (they take turns).
std::vector<DetectedFace> detect_faces(const Image& image);

}  // namespace mien::detect
