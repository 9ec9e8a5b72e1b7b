#include "gui/state_folder_banner.h"

#include <imgui.h>

#include "gui/state_folder.h"

namespace mien::gui {

void draw_state_folder_banner(const AppState& state, LayoutReport& layout) {
  if (!state.face.has_image() || !kept_in_state_folder(state.face.image_path)) {
    layout.text("banner", "");
    return;
  }
  const std::string text = "The photo's folder " + state.face.image_path.parent_path().string() +
                           " is read-only: this face's annotation and edit journal are kept in " +
                           state.face.annotation_path.parent_path().string();
  ImGui::PushStyleColor(ImGuiCol_ChildBg, ImVec4(0.55f, 0.35f, 0.05f, 1.0f));
  ImGui::BeginChild("state-folder-banner", ImVec2(0, ImGui::GetTextLineHeightWithSpacing() * 1.6f), false,
                    ImGuiWindowFlags_NoScrollbar);
  ImGui::SetCursorPos(ImVec2(8.0f, 4.0f));
  ImGui::TextUnformatted(text.c_str());
  ImGui::EndChild();
  ImGui::PopStyleColor();
  layout.item("banner");
  layout.text("banner", text);
}

}  // namespace mien::gui
