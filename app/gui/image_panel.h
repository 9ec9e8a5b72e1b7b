#pragma once
// One image area of the window: an ImageView (zoom/pan/mapping) and a GL canvas the
// size of the area, into which the warp renderer and the overlay renderer draw; the
// canvas is then shown through ImGui. Each area has its own canvas, because ImGui
// draws all of them later, at ImGui::Render.

#include <functional>
#include <memory>

#include <imgui.h>

#include "gl/canvas.h"
#include "gl/view_transform.h"
#include "gui/image_view.h"

namespace mien::gui {

class ImagePanel {
 public:
  ImageView view;

  /// Reserves `size` at the cursor as an interactive area (left, right, middle
  /// buttons) and lays out the view for an image of image_w x image_h.
  /// Returns whether the mouse is over the area.
  bool place(const char* id, ImVec2 size, int image_w, int image_h);

  /// The view as the GL renderers want it (framebuffer pixels of the canvas).
  gl::ViewTransform transform() const;

  /// Renders into the canvas with `draw` and adds the canvas to the window's draw list.
  void compose(const std::function<void(const gl::ViewTransform&)>& draw);

 private:
  std::unique_ptr<gl::Canvas> canvas_;
  float fb_scale_ = 1.0f;
};

}  // namespace mien::gui
