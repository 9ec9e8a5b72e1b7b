#include "gui/image_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace mien::gui {

bool ImagePanel::place(const char* id, ImVec2 size, int image_w, int image_h) {
  size.x = std::max(size.x, 16.0f);
  size.y = std::max(size.y, 16.0f);
  const ImVec2 min = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton(id, size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                                       ImGuiButtonFlags_MouseButtonMiddle);
  view.layout(min, size, image_w, image_h);
  fb_scale_ = ImGui::GetIO().DisplayFramebufferScale.x > 0 ? ImGui::GetIO().DisplayFramebufferScale.x : 1.0f;
  return ImGui::IsItemHovered();
}

gl::ViewTransform ImagePanel::transform() const {
  gl::ViewTransform t;
  t.view_width = std::max(1, static_cast<int>(std::lround(view.viewport_size.x * fb_scale_)));
  t.view_height = std::max(1, static_cast<int>(std::lround(view.viewport_size.y * fb_scale_)));
  t.zoom = static_cast<double>(view.scale * fb_scale_);
  t.offset = Vec2(view.offset.x * fb_scale_, view.offset.y * fb_scale_);
  return t;
}

void ImagePanel::compose(const std::function<void(const gl::ViewTransform&)>& draw) {
  const gl::ViewTransform t = transform();
  if (!canvas_) canvas_ = std::make_unique<gl::Canvas>();
  canvas_->resize(t.view_width, t.view_height);
  canvas_->begin({0.11f, 0.11f, 0.13f, 1.0f});
  draw(t);
  canvas_->end();
  const ImVec2 max(view.viewport_min.x + view.viewport_size.x, view.viewport_min.y + view.viewport_size.y);
  ImGui::GetWindowDrawList()->AddImage(
      reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(canvas_->texture_id())), view.viewport_min, max,
      ImVec2(0, 1), ImVec2(1, 0));
}

}  // namespace mien::gui
