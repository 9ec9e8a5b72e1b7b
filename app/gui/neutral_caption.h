#pragma once
// The caption over the Mix view's left panel. Mix adds the sliders' expression to the
// photo as it is, so a smile opened from a folder queue was shown as "neutral" and warped
// into a smile on a smile (a new-user walk-through). The app cannot see an expression, but
// it knows when a photo is a neutral (the bundled face, a training subject's neutral) and
// a file name often says what the photo shows ("013_smile.jpg"): the caption says which.

#include <filesystem>
#include <string>

namespace mien::gui {

struct NeutralCaption {
  std::string text;
  bool warning = false;  ///< the name names an expression: drawn in the warning colour
};

/// "neutral" when `known_neutral` or the name says neutral; "<word> photo, warped as if
/// neutral ..." (a warning) when a word of the file name names an expression (smile,
/// happy, sad, angry, fear, surprised, disgusted and their usual forms); else "photo,
/// taken as neutral".
NeutralCaption neutral_caption(const std::filesystem::path& photo, bool known_neutral);

}  // namespace mien::gui
