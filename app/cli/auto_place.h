#pragma once
// Automatic FCP placement for the commands that need a face's points (synth, overlay,
// batch, animate, detect): dlib finds the faces and places the 30 FCPs. Several faces
// in one photo are never guessed between: the caller must pick one with --face-index K,
// the faces being numbered from 0 in order of decreasing size (box area).

#include <optional>
#include <string>

#include "detect/face_placement.h"
#include "mien/image.h"
#include "mien/types.h"

namespace mien::cli {

class ArgParser;

/// The detector's placement (detect/face_placement.h: the one rule the app uses too).
using AutoPlacement = detect::FacePlacement;

/// Finds the faces in `image` (read from `image_path`, named in messages) and places the
/// chosen one's FCPs. Error when automatic landmarks are not in this build; FileError
/// naming the photo when no face is found, when several are and `face_index` is not
/// given, or when `face_index` is past the last face.
AutoPlacement place_fcps(const Image& image, const std::string& image_path, std::optional<int> face_index);

/// --face-index K when given (UsageError for a negative or non-integer K).
std::optional<int> face_index_option(const ArgParser& parser);

/// "placed the 30 FCPs automatically (dlib) on PHOTO: face 1 of 1, box 120,80-420,380, confidence 1.23"
std::string describe_placement(const AutoPlacement& placement, const std::string& image_path);

}  // namespace mien::cli
