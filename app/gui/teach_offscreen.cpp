#include "gui/teach_offscreen.h"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include "gl/canvas.h"
#include "gui/teach_fonts.h"
#include "mien/error.h"

namespace mien::gui {
namespace {

/// Owns the private context; gives the previous one back whatever happens.
class ScopedImGui {
 public:
  ScopedImGui() : previous_(ImGui::GetCurrentContext()) {
    context_ = ImGui::CreateContext();
    ImGui::SetCurrentContext(context_);
  }
  ~ScopedImGui() {
    if (backend_) ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext(context_);
    ImGui::SetCurrentContext(previous_);
  }
  void init_backend() {
    if (!ImGui_ImplOpenGL3_Init("#version 330")) throw Error("teach: cannot initialise Dear ImGui's OpenGL 3 backend");
    backend_ = true;
  }

 private:
  ImGuiContext* previous_;
  ImGuiContext* context_ = nullptr;
  bool backend_ = false;
};

}  // namespace

Image render_teach_page(const TeachInputs& in, const TeachSettings& settings, int width, int height) {
  ScopedImGui scope;
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DeltaTime = 1.0f / 60.0f;
  ImGui::StyleColorsDark();
  add_teach_fonts();
  scope.init_backend();

  gl::Canvas target;
  target.resize(width, height);
  Image out;
  {
    TeachView view;
    view.settings = settings;
    // Two frames: the first settles ImGui's layout (item sizes known from frame one).
    for (int frame = 0; frame < 2; ++frame) {
      ImGui_ImplOpenGL3_NewFrame();
      ImGui::NewFrame();
      ImGui::SetNextWindowPos(ImVec2(0, 0));
      ImGui::SetNextWindowSize(io.DisplaySize);
      ImGui::Begin("teach-page", nullptr,
                   ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                       ImGuiWindowFlags_NoScrollbar);
      view.draw_page(in, ImGui::GetContentRegionAvail(), nullptr);
      ImGui::End();
      ImGui::Render();
      target.begin({0.08f, 0.08f, 0.09f, 1.0f});
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      target.end();
    }
    out = target.read_back();
  }
  return out;
}

}  // namespace mien::gui
