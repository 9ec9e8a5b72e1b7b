#pragma once
// The 30 FCPs of one face placed by the detector, as every front end does it (`mien
// detect`, synth/batch without --fcp, the app's Auto-place and its batch over a queue):
// the faces are numbered by size (largest first), several faces are never guessed
// between, and the coincident inner lips of a closed mouth are parted by half a pixel.
// One function, so the app's points equal `mien detect`'s.

#include <optional>
#include <string>

#include "mien/image.h"
#include "mien/types.h"

namespace mien::detect {

struct FacePlacement {
  Shape fcp30;               ///< pixels, schema order
  Shape ibug68;              ///< dlib's 68 points, pixels
  int face_index = 0;        ///< which face, in order of decreasing size
  int faces_found = 0;
  double left = 0, top = 0, right = 0, bottom = 0;  ///< the detector's box, pixels
  double score = 0;          ///< the detector's confidence
};

/// Finds the faces in `image` (named `image_path` in messages) and places the chosen
/// one's FCPs. Error when automatic landmarks are not in this build; FileError naming the
/// photo when no face is found, when several are and `face_index` is not given, or when
/// `face_index` is past the last face.
FacePlacement place_face(const Image& image, const std::string& image_path, std::optional<int> face_index);

}  // namespace mien::detect
