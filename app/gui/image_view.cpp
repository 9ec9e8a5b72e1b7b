#include "gui/image_view.h"

#include <algorithm>
#include <cmath>

#include <GLFW/glfw3.h>

namespace mien::gui {

void ImageView::layout(ImVec2 min, ImVec2 size, int image_w, int image_h) {
  const bool resized = std::abs(size.x - last_size_.x) > 0.5f || std::abs(size.y - last_size_.y) > 0.5f;
  const bool new_image = image_w != image_width || image_h != image_height;
  viewport_min = min;
  viewport_size = size;
  image_width = image_w;
  image_height = image_h;
  last_size_ = size;
  if (fit_pending || new_image || resized) fit();
}

float ImageView::fit_scale() const {
  if (image_width <= 0 || image_height <= 0 || viewport_size.x <= 1 || viewport_size.y <= 1) return scale;
  const float margin = 8.0f;
  return std::max(0.01f, std::min((viewport_size.x - 2 * margin) / static_cast<float>(image_width),
                                  (viewport_size.y - 2 * margin) / static_cast<float>(image_height)));
}

void ImageView::zoom_to(Vec2 min, Vec2 max, float max_scale) {
  const float w = std::max(1.0f, static_cast<float>(max.x - min.x)), h = std::max(1.0f, static_cast<float>(max.y - min.y));
  if (viewport_size.x <= 1 || viewport_size.y <= 1) return;
  scale = std::clamp(std::min(viewport_size.x / w, viewport_size.y / h), fit_scale(), std::max(max_scale, fit_scale()));
  const float cx = static_cast<float>(min.x + max.x) * 0.5f, cy = static_cast<float>(min.y + max.y) * 0.5f;
  offset = ImVec2(viewport_size.x * 0.5f - cx * scale, viewport_size.y * 0.5f - cy * scale);
}

void ImageView::fit() {
  fit_pending = false;
  if (image_width <= 0 || image_height <= 0 || viewport_size.x <= 1 || viewport_size.y <= 1) return;
  scale = fit_scale();
  offset = ImVec2((viewport_size.x - scale * static_cast<float>(image_width)) * 0.5f,
                  (viewport_size.y - scale * static_cast<float>(image_height)) * 0.5f);
}

void ImageView::zoom_at(ImVec2 screen, float factor) {
  const Vec2 anchor = to_image(screen);
  scale = std::clamp(scale * factor, 0.02f, 64.0f);
  offset = ImVec2(screen.x - viewport_min.x - static_cast<float>(anchor.x) * scale,
                  screen.y - viewport_min.y - static_cast<float>(anchor.y) * scale);
}

ImVec2 ImageView::to_screen(Vec2 pixel) const {
  return ImVec2(viewport_min.x + offset.x + static_cast<float>(pixel.x) * scale,
                viewport_min.y + offset.y + static_cast<float>(pixel.y) * scale);
}

Vec2 ImageView::to_image(ImVec2 screen) const {
  return Vec2((screen.x - viewport_min.x - offset.x) / scale,
              (screen.y - viewport_min.y - offset.y) / scale);
}

ImVec2 ImageView::image_min() const { return to_screen(Vec2(0, 0)); }
ImVec2 ImageView::image_max() const { return to_screen(Vec2(image_width, image_height)); }

bool ImageView::contains_image_point(Vec2 p) const {
  return p.x >= 0 && p.y >= 0 && p.x < image_width && p.y < image_height;
}

bool ImageView::navigate(bool hovered) {
  ImGuiIO& io = ImGui::GetIO();
  if (hovered && io.MouseWheel != 0.0f)
    zoom_at(io.MousePos, std::pow(1.2f, io.MouseWheel));
  const bool space = ImGui::IsKeyDown(GLFW_KEY_SPACE) && !io.WantTextInput;
  if (!panning_ && hovered &&
      (ImGui::IsMouseClicked(ImGuiMouseButton_Middle) || (space && ImGui::IsMouseClicked(ImGuiMouseButton_Left))))
    panning_ = true;
  if (panning_) {
    offset.x += io.MouseDelta.x;
    offset.y += io.MouseDelta.y;
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Middle) && !ImGui::IsMouseDown(ImGuiMouseButton_Left))
      panning_ = false;
  }
  return panning_ || space;
}

void draw_image(ImDrawList* draw, const ImageView& view, ImTextureID texture, ImVec2 uv0, ImVec2 uv1) {
  const ImVec2 vmax(view.viewport_min.x + view.viewport_size.x, view.viewport_min.y + view.viewport_size.y);
  draw->PushClipRect(view.viewport_min, vmax, true);
  draw->AddRectFilled(view.viewport_min, vmax, IM_COL32(28, 28, 32, 255));
  draw->AddImage(texture, view.image_min(), view.image_max(), uv0, uv1);
  draw->PopClipRect();
}

}  // namespace mien::gui
