#pragma once
// The Teach view's fonts: DejaVu Sans (Debian's fonts-dejavu-core) at a classroom size
// and at a presenter size, added to the current ImGui context's atlas. Where the font
// file is missing, ImGui's own font scaled to the same sizes stands in.

#include <imgui.h>

namespace mien::gui {

inline constexpr float kTeachFontSize = 15.0f;
inline constexpr float kPresenterFontSize = 23.0f;

/// Adds both fonts to the current context's atlas. Call before the atlas texture is
/// built (before the renderer backend's first NewFrame). The default font stays first.
void add_teach_fonts();
/// The font for the page (nullptr before add_teach_fonts: then use the current font).
ImFont* teach_font(bool presenter);

}  // namespace mien::gui
