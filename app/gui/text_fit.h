#pragma once
// Fitting a line of text into a width: a status message longer than the room left of
// the statistics is cut and ends in "...", never drawn over them. No ImGui here: the
// width of a string is measured by the caller's function (ImGui::CalcTextSize in the
// app, a fixed advance in the tests).

#include <functional>
#include <string>
#include <string_view>

namespace mien::gui {

using TextWidth = std::function<float(std::string_view)>;

/// `text` when it fits `max_width`, else its longest prefix (cut at a UTF-8 character
/// boundary) followed by "..." that fits; "" when not even "..." fits.
std::string elide_to_width(const std::string& text, float max_width, const TextWidth& width);

}  // namespace mien::gui
