#pragma once
// The app: state, commands, panels and the GL renderers, one frame at a time.
// gui.cpp owns the window and the ImGui context and calls frame() between
// ImGui::NewFrame() and ImGui::Render().

#include <deque>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "gl/overlay_renderer.h"
#include "gl/warp_renderer.h"
#include "gui/app_state.h"
#include "gui/commands.h"
#include "gui/documents.h"
#include "gui/file_dialog.h"
#include "gui/layout_report.h"
#include "gui/live_warp.h"
#include "gui/panels.h"

struct GLFWwindow;

namespace mien::gui {

class App {
 public:
  App(AppOptions options, GLFWwindow* window);
  ~App();

  /// Builds one frame of UI (and renders the image canvases).
  void frame();
  /// Called after ImGui's draw data is rendered, before the buffer swap.
  void after_render(int framebuffer_w, int framebuffer_h);
  /// True while something animates or is dragged: the loop should not wait for events.
  bool busy() const;
  /// The window's close button was pressed: ask about unsaved work or exit.
  void on_close_requested();
  bool should_exit() const { return exit_now_; }
  void on_drop(const std::vector<std::string>& paths);
  /// A key press or repeat from GLFW (queued: a tap shorter than a frame still counts).
  struct KeyEvent {
    int key = 0;
    int mods = 0;
  };
  /// Time the last frame took from NewFrame to after the buffer swap (ms): what a frame
  /// costs, unlike the interval between frames, which waits for input.
  void note_frame_cost(double ms);
  void on_key(int key, int mods) { key_queue_.push_back({key, mods}); }
  /// This frame's key presses (bindings consume theirs; panels may read the rest).
  const std::vector<KeyEvent>& key_events() const { return keys_; }
  /// Recomputes the window title (with the unsaved marker).
  std::string title() const;

  // ---- edits (undo) ----
  /// Records the state before an edit named `label` (one undo step).
  void record(const std::string& label);
  /// Call after changing s.edit.points: mirrors them into a linked training photo.
  void points_changed();
  /// Call after changing s.edit.training.
  void training_changed() { ++s.edit.training_revision; }
  /// After an ImGui widget: one drag/typing session = one undo step.
  void undo_guard(const std::string& label);

  // ---- files ----
  void open_path(const std::filesystem::path& path);
  void open_face(LoadedFace loaded);
  bool save_all();
  void save_face_as(const std::filesystem::path& path);
  void save_training_as(const std::filesystem::path& path);
  void load_model_file(const std::filesystem::path& path);
  void export_frame(const std::filesystem::path& path);
  void export_animation(const std::filesystem::path& folder);
  void open_training_photo(int subject, int entry);
  /// Adds a subject whose neutral is `photo` (with its annotation when one exists).
  void add_training_subject(const std::filesystem::path& photo);
  /// Adds an expressive photo (unlabelled) to subject `subject`.
  void add_expressive_photo(int subject, const std::filesystem::path& photo);
  std::filesystem::path dialog_dir() const;

  AppState s;
  CommandRegistry commands;
  FileDialog dialog;
  LayoutReport layout;
  std::unique_ptr<gl::WarpRenderer> warp;
  std::unique_ptr<gl::OverlayRenderer> overlay;
  LiveWarp live;
  AnnotatePanel annotate_panel;
  TrainPanel train_panel;
  MixPanel mix_panel;
  TeachPanel teach_panel;
  bool ffmpeg_available = false;
  double now = 0.0;  ///< glfwGetTime() at the start of this frame

 private:
  void register_commands();
  void handle_key_bindings();
  void draw_menu_bar();
  void draw_toolbar();
  void draw_status_bar();
  void draw_modals();
  void run_pending_script();
  void autosave_if_due();
  void update_stats();
  void remove_autosave();
  void set_view(View v);
  void new_model(TrainResult result);

  GLFWwindow* window_;
  std::vector<KeyEvent> key_queue_;
  std::vector<KeyEvent> keys_;
  std::optional<Editable> guard_before_;
  Editable frame_start_edit_;
  std::deque<std::pair<std::string, std::string>> script_;
  int script_wait_frames_ = 0;
  int frame_index_ = 0;
  std::string screenshot_path_;
  bool exit_now_ = false;
  bool ask_unsaved_ = false;
  bool closing_ = false;
  double last_frame_time_ = 0.0;
  friend struct AnnotatePanel;
  friend struct TrainPanel;
  friend struct MixPanel;
  friend struct TeachPanel;
};

}  // namespace mien::gui
