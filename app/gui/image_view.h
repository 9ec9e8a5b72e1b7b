#pragma once
// Zoom and pan of an image inside a screen rectangle, and the mapping between image
// pixels (mien's convention: x right, y down, pixel centres at +0.5) and screen
// points. The view is stored relative to the viewport, so two viewports of the same
// size (neutral | synthesized) can share one view.

#include <imgui.h>

#include "mien/types.h"

namespace mien::gui {

struct ImageView {
  float scale = 1.0f;        ///< screen points per image pixel
  ImVec2 offset{0, 0};       ///< screen position of image pixel corner (0,0), relative to the viewport
  bool fit_pending = true;   ///< fit on the next layout (new image, window resized, "fit")
  // Set by layout() each frame:
  ImVec2 viewport_min{0, 0};
  ImVec2 viewport_size{0, 0};
  int image_width = 0;
  int image_height = 0;

  /// Places the viewport for this frame; fits when fit_pending or the size changed.
  void layout(ImVec2 min, ImVec2 size, int image_w, int image_h);
  void fit();
  /// The scale fit() would choose (the viewport and image of the last layout).
  float fit_scale() const;
  /// Shows the image rectangle [min, max] (pixels) as large as the viewport allows,
  /// centred, never zooming out past fit nor in past `max_scale`.
  void zoom_to(Vec2 min, Vec2 max, float max_scale = 8.0f);
  /// Zooms by `factor` keeping the image point under `screen` fixed.
  void zoom_at(ImVec2 screen, float factor);

  ImVec2 to_screen(Vec2 pixel) const;
  Vec2 to_image(ImVec2 screen) const;
  /// Screen rectangle of the whole image.
  ImVec2 image_min() const;
  ImVec2 image_max() const;
  bool contains_image_point(Vec2 pixel) const;

  /// Wheel zoom at the cursor, middle-drag and space+left-drag pan, while `hovered`.
  /// Returns true while a pan is in progress (the left button then is not a click).
  bool navigate(bool hovered);

 private:
  bool panning_ = false;
  ImVec2 last_size_{0, 0};
};

/// Draws `texture` in the view, clipped to the viewport, with a checker-free dark backdrop.
void draw_image(ImDrawList* draw, const ImageView& view, ImTextureID texture,
                ImVec2 uv0 = ImVec2(0, 0), ImVec2 uv1 = ImVec2(1, 1));

}  // namespace mien::gui
