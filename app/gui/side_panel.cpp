#include "gui/side_panel.h"

#include <algorithm>

#include <imgui.h>

#include "gui/app.h"

namespace mien::gui {

float SidePanelLayout::effective_width(float window_w) const {
  if (collapsed) return 0.0f;
  const float most = std::max(0.0f, kMaxShare * window_w);
  return std::min(std::max(width, kMinWidth), most);
}

void draw_side_splitter(App& app, float height) {
  SidePanelLayout& side = app.state.side;
  const float w = 6.0f;
  ImGui::InvisibleButton("##side-splitter", ImVec2(w, std::max(height, 1.0f)));
  app.layout.item("side.splitter");
  const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
  if (hovered || active) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
  if (active && ImGui::GetIO().MouseDelta.x != 0.0f) {
    if (side.collapsed) {
      side.collapsed = false;
      side.width = SidePanelLayout::kMinWidth;
    }
    // From what is shown (the share may have clamped it), so the drag follows the cursor.
    side.width = side.effective_width(ImGui::GetIO().DisplaySize.x) + ImGui::GetIO().MouseDelta.x;
    side.width = std::clamp(side.width, SidePanelLayout::kMinWidth, SidePanelLayout::kMaxShare * ImGui::GetIO().DisplaySize.x);
  }
  if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) side.collapsed = !side.collapsed;
  const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
  const ImU32 colour = ImGui::GetColorU32(active ? ImGuiCol_SeparatorActive : hovered ? ImGuiCol_SeparatorHovered : ImGuiCol_Separator);
  ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(min.x + 2, min.y), ImVec2(max.x - 2, max.y), colour);
}

}  // namespace mien::gui
