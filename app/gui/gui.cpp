// run_app: the window, the GL context, Dear ImGui, and the event loop. The loop waits
// for events when nothing moves, so an idle window uses no CPU.
#include "gui/gui.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "gl/gl_loader.h"
#include "gui/app.h"
#include "gui/chrome.h"
#include "gui/click_counter.h"
#include "gui/teach_fonts.h"
#include "gui/warm_memory.h"
#include "mien/error.h"

namespace mien::gui {
namespace {

std::vector<std::string> g_dropped;  // filled by the GLFW drop callback, drained each frame

void on_drop(GLFWwindow*, int count, const char** paths) {
  for (int i = 0; i < count; ++i) g_dropped.emplace_back(paths[i]);
}

ClickCounter g_clicks;  // double clicks from the events, not the frames (click_counter.h)

void on_mouse_button(GLFWwindow* window, int button, int action, int) {
  if (button != GLFW_MOUSE_BUTTON_LEFT || action != GLFW_PRESS) return;
  double x = 0, y = 0;
  glfwGetCursorPos(window, &x, &y);
  g_clicks.press(glfwGetTime(), x, y);
}

void on_key(GLFWwindow* window, int key, int, int action, int mods) {
  // Installed before ImGui's backend, which chains to it.
  if (action == GLFW_RELEASE) return;
  if (auto* app = static_cast<App*>(glfwGetWindowUserPointer(window))) app->on_key(key, mods);
}

void on_glfw_error(int code, const char* text) { std::fprintf(stderr, "mien: GLFW error %d: %s\n", code, text); }

/// The screenshot app.screenshot asked for: the back buffer just rendered, as a PNG.
void save_screenshot(App& app, int fb_w, int fb_h) {
  const std::string path = app.take_screenshot_request();
  if (path.empty()) return;
  Image shot(fb_w, fb_h, 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, fb_w, fb_h, GL_RGBA, GL_UNSIGNED_BYTE, shot.pixels.data());
  Image flipped(fb_w, fb_h, 4);  // GL rows are bottom-up
  for (int y = 0; y < fb_h; ++y) std::copy_n(shot.row(fb_h - 1 - y), shot.stride(), flipped.row(y));
  try {
    save_png(path, flipped);
    app.state.messages.info("screenshot " + path);
  } catch (const std::exception& e) {
    app.state.messages.error(e.what());
  }
}

void on_close(GLFWwindow* window) {
  // Closing is decided by the app (it may ask about unsaved work).
  glfwSetWindowShouldClose(window, GLFW_FALSE);
  if (auto* app = static_cast<App*>(glfwGetWindowUserPointer(window))) app->on_close_requested();
}

}  // namespace

int run_app(const std::vector<std::string>& args) {
  AppOptions options = parse_app_options(args);  // UsageError: exit 2 (cli.cpp)
  if (options.help) {
    std::printf("%s", app_usage().c_str());
    return 0;
  }
  WarmMemory::keep_freed_blocks();  // before the GL driver allocates (warm_memory.h)
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) throw Error("cannot start the desktop app (no display?). Headless commands: mien --help");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(options.window_width, options.window_height, "mien", nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    throw Error("cannot create an OpenGL 3.3 core window");
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  std::exception_ptr failure;  // rethrown after the cleanup below
  bool imgui_glfw = false, imgui_gl = false;
  try {
    gl::load_gl_functions(glfwGetProcAddress);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // layout is fixed by the app, not remembered
    ImGui::StyleColorsDark();
    // The dark style "dims" behind a dialog with a light grey at 35%, which on a bright
    // photo changes nearly nothing: the dialog seemed to float over a live face. A real
    // dim, and a dialog that the photo does not show through.
    ImGui::GetStyle().Colors[ImGuiCol_ModalWindowDimBg] = ImVec4(0.0f, 0.0f, 0.0f, 0.55f);
    ImGui::GetStyle().Colors[ImGuiCol_PopupBg].w = 1.0f;
    add_teach_fonts();  // the app's font stays first; the Teach page pushes its own
    glfwSetKeyCallback(window, on_key);
    glfwSetMouseButtonCallback(window, on_mouse_button);  // before ImGui's backend, which calls it first
    imgui_glfw = ImGui_ImplGlfw_InitForOpenGL(window, true);
    imgui_gl = ImGui_ImplOpenGL3_Init("#version 330");
    if (!imgui_glfw || !imgui_gl) throw Error("cannot initialise Dear ImGui's GLFW/OpenGL 3 backends");
    {
      App app(std::move(options), glfwGetTime());
      // The renderers now, in the window's context: a shader that fails stops the app
      // here with its file and log, before the first frame.
      app.warp_renderer();
      app.overlay_renderer();
      glfwSetWindowUserPointer(window, &app);
      glfwSetDropCallback(window, on_drop);
      glfwSetWindowCloseCallback(window, on_close);
      std::string title;
      const char* delay_env = std::getenv("MIEN_TEST_FRAME_DELAY_MS");
      const double test_frame_delay_ms = delay_env ? std::atof(delay_env) : 0.0;
      int idle_frames = 0;
      double render_ms = 0.0, swap_ms = 0.0;  // the frame before's, for the frame log (frame_log.h)
      while (!app.should_exit()) {
        app.phases.render_ms = render_ms;
        app.phases.swap_ms = swap_ms;
        // Keep drawing a few frames after the last event so ImGui settles (hover,
        // popups), then sleep until something happens.
        // The frame log's events column: this wait and the backends' new frame below
        // (which ask the X server for the cursor and the window's size).
        PhaseTimer events_timer(app.phases.events_ms);
        if (app.busy() || ImGui::IsAnyMouseDown() || idle_frames < 3) glfwPollEvents();
        else glfwWaitEventsTimeout(0.5);
        if (!g_dropped.empty()) {
          app.on_drop(g_dropped);
          g_dropped.clear();
          idle_frames = 0;
        }
        const double frame_start = glfwGetTime();
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        // A double click ImGui's frames may have missed (a widget that acts on it asks
        // IsMouseDoubleClicked while hovered: the file dialog's entries). In 1.86 that
        // reads the click count; MouseDoubleClicked is its older mirror.
        if (g_clicks.take_double_click()) {
          ImGuiIO& mouse = ImGui::GetIO();
          mouse.MouseClickedCount[ImGuiMouseButton_Left] = 2;
          mouse.MouseDoubleClicked[ImGuiMouseButton_Left] = true;
        }
        events_timer.stop();
        const ImGuiIO& io = ImGui::GetIO();
        const bool input = io.MouseDelta.x != 0 || io.MouseDelta.y != 0 || io.MouseWheel != 0 ||
                           ImGui::IsAnyMouseDown() || io.InputQueueCharacters.Size > 0;
        idle_frames = input ? 0 : idle_frames + 1;
        draw_frame(app, glfwGetTime());
        if (app.had_keys()) idle_frames = 0;  // a key's effect (a popup) is drawn at once
        render_ms = swap_ms = 0.0;
        PhaseTimer render_timer(render_ms);
        ImGui::Render();
        int fb_w = 0, fb_h = 0;
        glfwGetFramebufferSize(window, &fb_w, &fb_h);
        glViewport(0, 0, fb_w, fb_h);
        glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        save_screenshot(app, fb_w, fb_h);
        render_timer.stop();
        {
          PhaseTimer timer(swap_ms);
          glfwSwapBuffers(window);
        }
        app.note_frame_cost((glfwGetTime() - frame_start) * 1000.0);
        if (std::string t = app.title(); t != title) {
          glfwSetWindowTitle(window, t.c_str());
          title = t;
        }
        // MIEN_TEST_FRAME_DELAY_MS: every frame made that much slower, as a loaded
        // machine makes them (the GUI test of double clicks in slow frames).
        if (test_frame_delay_ms > 0) std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(test_frame_delay_ms));
      }
      glfwSetWindowUserPointer(window, nullptr);
    }
  } catch (...) {
    failure = std::current_exception();
  }
  if (imgui_gl) ImGui_ImplOpenGL3_Shutdown();
  if (imgui_glfw) ImGui_ImplGlfw_Shutdown();
  if (ImGui::GetCurrentContext()) ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  if (failure) std::rethrow_exception(failure);
  return 0;
}

}  // namespace mien::gui
