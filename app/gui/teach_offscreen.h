#pragma once
// A Teach page rendered into an image, without a window: a private ImGui context with
// Dear ImGui's OpenGL 3 backend draws the page into an offscreen canvas in whatever GL
// context is current (OSMesa for `mien teach`, the app's window for its PNG export),
// then restores the ImGui context it found.

#include "gui/teach_view.h"
#include "mien/image.h"

namespace mien::gui {

/// The page of settings.step at width x height points (RGBA, top row first). Throws
/// GlUnavailable / Error when GL or the backend cannot be set up.
Image render_teach_page(const TeachInputs& in, const TeachSettings& settings, int width, int height);

}  // namespace mien::gui
