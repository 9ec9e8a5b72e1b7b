#include "gui/teach_fonts.h"

#include <cstring>
#include <filesystem>

namespace mien::gui {
namespace {

constexpr const char* kRegularName = "teach-regular";
constexpr const char* kPresenterName = "teach-presenter";

ImFont* add(const char* name, float size) {
  ImGuiIO& io = ImGui::GetIO();
  ImFontConfig config;
  std::strncpy(config.Name, name, sizeof config.Name - 1);
  config.OversampleH = 2;
  config.OversampleV = 2;
  static const char* candidates[] = {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                                     "/usr/share/fonts/dejavu/DejaVuSans.ttf"};
  for (const char* path : candidates) {
    std::error_code ec;
    if (std::filesystem::exists(path, ec)) {
      static const ImWchar ranges[] = {0x0020, 0x00FF, 0x0391, 0x03C9, 0x2190, 0x2193, 0x2212, 0x2212, 0};
      if (ImFont* f = io.Fonts->AddFontFromFileTTF(path, size, &config, ranges)) return f;
    }
  }
  config.SizePixels = size;
  return io.Fonts->AddFontDefault(&config);
}

ImFont* find(const char* name) {
  const ImGuiIO& io = ImGui::GetIO();
  for (ImFont* f : io.Fonts->Fonts)
    if (f->ConfigData && std::strcmp(f->ConfigData->Name, name) == 0) return f;
  return nullptr;
}

}  // namespace

void add_teach_fonts() {
  ImGuiIO& io = ImGui::GetIO();
  if (io.Fonts->Fonts.empty()) io.Fonts->AddFontDefault();  // stays the app's font
  if (!find(kRegularName)) add(kRegularName, kTeachFontSize);
  if (!find(kPresenterName)) add(kPresenterName, kPresenterFontSize);
}

ImFont* teach_font(bool presenter) { return find(presenter ? kPresenterName : kRegularName); }

}  // namespace mien::gui
