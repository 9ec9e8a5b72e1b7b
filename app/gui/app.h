#pragma once
// The app without its window: state, the commands table, files, export, undo and the
// --exec script. No GLFW or ImGui call is made here and no GL context is needed to
// construct an App or run its commands, so it can be driven headless (tests/app); the
// GL renderers are made on first use (warp_renderer()), by the drawing code or by an
// export, inside the window's context. The window side is gui.cpp (the GLFW loop),
// chrome.cpp (menu, toolbar, status bar, modals) and the panels (*_panel.cpp).
//
// The files of App's members, by concern:
//   app.cpp           construction, frame bookkeeping, edits and undo sessions, keys
//   app_commands.cpp  the commands table (names, menu labels, shortcuts, actions)
//   app_files.cpp     open, save, recent files, autosave, training-set photos
//   app_export.cpp    frame and animation export (ffmpeg through an argv)
//   app_queue.cpp     the face queue: open, step (saving on moving on), batch auto-place, batch export
//   app_jobs.cpp      the long tasks run as background jobs (photo loading, auto-place, training)

#include <deque>
#include <functional>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gl/overlay_renderer.h"
#include "gl/warp_renderer.h"
#include "gui/background_job.h"
#include "gui/app_state.h"
#include "gui/commands.h"
#include "gui/documents.h"
#include "gui/file_dialog.h"
#include "gui/queue_state_file.h"
#include "gui/frame_log.h"
#include "gui/layout_report.h"
#include "gui/live_warp.h"
#include "gui/panels.h"
#include "mien/model.h"

namespace mien::gui {

struct QueueThumbnails;

class App {
 public:
  /// Opens the options' files (or the bundled face) and the bundled model. `now` is the
  /// clock (seconds) the frame times are measured from. Needs no window and no GL.
  explicit App(AppOptions options, double now = 0.0);
  ~App();

  // ---- frames (the window calls these around its drawing; tests call them directly) ----
  /// Start of a frame at time `now` (seconds): script steps that are due, the animation clock.
  void begin_frame(double now);
  /// End of a frame: autosave, frame-time bookkeeping, a pending quit request.
  void end_frame();
  /// True while something animates or a script runs: the loop should not wait for events.
  bool busy() const;
  /// The window's close button or file.quit: asks about unsaved work (unsaved_prompt) or exits.
  void on_close_requested();
  bool should_exit() const { return exit_now_; }
  void on_drop(const std::vector<std::string>& paths);
  /// Time the last frame took from NewFrame to after the buffer swap (ms): what a frame
  /// costs, unlike the interval between frames, which waits for input.
  void note_frame_cost(double ms);
  /// Recomputes the window title (with the unsaved marker).
  std::string title() const;
  int frame_index() const { return frame_index_; }

  // ---- keys ----
  /// A key press or repeat (GLFW key code and modifier bits), queued: a tap shorter
  /// than a frame still counts.
  struct KeyEvent {
    int key = 0;
    int mods = 0;
  };
  void on_key(int key, int mods) { key_queue_.push_back({key, mods}); }
  /// Runs the commands bound to this frame's queued keys, unless `blocked` (a modal or
  /// the file dialog is open); with `text_input` (a text field has focus) only chords
  /// with Ctrl count. The keys no binding took stay in key_events() for the panels.
  void dispatch_keys(bool blocked, bool text_input);
  const std::vector<KeyEvent>& key_events() const { return keys_; }
  /// True when this frame had key presses (bound or not): the loop then draws a few
  /// more frames at once, so what a key opened (the quit question) appears without
  /// waiting for the next event.
  bool had_keys() const { return had_keys_; }

  // ---- edits (undo) ----
  /// Records the state before an edit named `label` (one undo step).
  void record(const std::string& label);
  /// Call after changing state.edit.points: mirrors them into a linked training photo.
  void points_changed();
  /// Call after changing state.edit.training.
  void training_changed() { ++state.edit.training_revision; }
  /// One widget session (a drag, or typing into a field) over state.edit is one undo
  /// step. `started`: the widget was activated this frame; `finished`: released after an
  /// edit; `ended`: released. A widget may already change the state in the frame it is
  /// activated, so `revert` puts this frame's change back into the copy taken when the
  /// session starts: the state is copied once per session, never per frame.
  void edit_session(const std::string& label, bool started, bool finished, bool ended,
                    const std::function<void(Editable&)>& revert);

  // ---- files (app_files.cpp) ----
  void open_path(const std::filesystem::path& path);
  /// The command line's files: a folder, or several photos, become a queue (app_queue.cpp).
  void open_startup_files(const std::vector<std::string>& files);
  void open_face(LoadedFace loaded);
  /// A large photo's pixels, landing under its preview (app_jobs.cpp): the open face's
  /// points, undo and view are kept; the renderer swaps the preview for `display`.
  void photo_arrived(Image image, Image display, int display_factor);
  /// Closes the open face when it is a preview whose photo will not arrive (its load
  /// was cancelled or failed).
  void close_loading_face();
  /// Ctrl+S: what the current view edits and nothing else (Annotate, Mix, Teach: the
  /// open face's annotation; Train: the training set).
  void save_current_view();
  /// Everything unsaved (the quit question's "Save and quit"): the annotation, the
  /// training set, the trained model; true when nothing is left unsaved.
  bool save_all();
  /// The quit question's "Save all": saves every unsaved document in turn, asking for a
  /// file (one dialog after another) for each that has none yet, and quits when nothing
  /// is left unsaved. A cancelled dialog or a failed save stops it, without quitting.
  void save_all_and_quit();
  bool saving_to_quit() const { return saving_to_quit_; }
  bool save_face();      ///< the annotation (Save As for the bundled face); true when saved
  bool save_training();  ///< the training set (asks where when never saved); true when saved
  void save_model_as(const std::filesystem::path& path);
  void save_face_as(const std::filesystem::path& path);
  void save_training_as(const std::filesystem::path& path);
  void load_model_file(const std::filesystem::path& path);
  void import_points_file(const std::filesystem::path& path);
  void export_points(const std::filesystem::path& path);
  void open_training_photo(int subject, int entry);
  /// Adds a subject whose neutral is `photo` (with its annotation when one exists).
  void add_training_subject(const std::filesystem::path& photo);
  /// Adds an expressive photo (unlabelled) to subject `subject`.
  void add_expressive_photo(int subject, const std::filesystem::path& photo);
  /// Restores the offered autosave (state.autosave_offer) as an unsaved edit.
  void restore_autosave();
  void discard_autosave();
  void remove_autosave();
  /// After saving the face to `saved_to`: compacts its edit journal to the saved points.
  void compact_journal(const std::filesystem::path& saved_to);
  /// Waits for the edit journal's writer to finish what it was asked (journal_writer.h),
  /// before a face's annotation and journal are read back from disk; the wait goes in
  /// the frame log's journal_ms.
  void settle_journal();
  std::filesystem::path dialog_dir() const;

  // ---- the face queue (app_queue.cpp) ----
  /// Makes `queue` the queue and opens its first face (Annotate view).
  void open_queue(FaceQueue queue, const std::string& what);
  /// Saves the current face when it has unsaved points, then opens face `index`.
  /// False (and the current face kept) when the save failed.
  bool queue_go(std::size_t index);
  void queue_step(int delta);
  /// Auto-places every face of the queue that has no point yet (a background job).
  void queue_auto_place_all();
  /// Batch export of the queue's complete faces: `format` pts | tem | csv | set, into
  /// `target` (a folder for pts/tem, a file for csv/set). A background job.
  void queue_export(const std::string& format, const std::filesystem::path& target);

  // ---- background jobs (app_jobs.cpp) ----
  /// Opens a photo on a worker thread (large photos: a downscaled copy is shown first).
  void open_photo_in_background(const std::filesystem::path& photo, std::function<void()> then = {});
  /// Auto-places the open face on a worker thread; the result is one undo step.
  void auto_place_in_background();
  /// Applies finished jobs' results and reports how they ended (each frame).
  void poll_jobs();

  // ---- export (app_export.cpp; these render, so they need the window's GL context) ----
  void export_frame(const std::filesystem::path& path);
  void export_animation(const std::filesystem::path& folder);

  // ---- the GL renderers, made on first use (inside the window's GL context) ----
  gl::WarpRenderer& warp_renderer();
  gl::OverlayRenderer& overlay_renderer();
  bool has_renderers() const { return warp_ != nullptr; }

  /// A screenshot asked for by app.screenshot, taken by the window after rendering.
  std::string take_screenshot_request();

  /// Bumps every image view's fit request (view.fit, a new photo).
  void fit_views();
  void new_model(TrainResult result);

  AppState state;
  CommandRegistry commands;
  FileDialog dialog;
  LayoutReport layout;
  LiveWarp live;
  AnnotatePanel annotate_panel;
  TrainPanel train_panel;
  MixPanel mix_panel;
  TeachPanel teach_panel;
  BackgroundJob job;  ///< the one long task running off the UI thread (background_job.h)
  std::unique_ptr<QueueThumbnails> thumbnails;  ///< the queue strip's (queue_panel.h); made when first drawn
  bool ffmpeg_available = false;
  double now = 0.0;  ///< the clock at the start of this frame (seconds)
  /// Set when a queue face starts from Auto-place while it is a preview (app_queue.cpp).
  bool auto_place_when_loaded = false;
  /// Set when a close needs the "Unsaved changes" question; the chrome asks it.
  bool unsaved_prompt = false;
  /// Set when Auto-place would replace points already placed: the chrome asks first
  /// ("Replace" runs auto_place_in_background, "Keep mine" drops it).
  bool auto_place_prompt = false;
  /// Where this frame's time went (ms), for the frame log's phase columns: the window
  /// loop and the panels add to it (PhaseTimer, frame_log.h); end_frame logs and clears
  /// it. render and swap come after end_frame, so the loop hands them to the next frame.
  FrameLog::Frame phases;

 private:
  void register_commands();  // app_commands.cpp
  void register_queue_commands();  // app_queue.cpp
  void run_pending_script();
  void continue_saving_to_quit();
  void autosave_if_due();
  void update_stats();
  void queue_points_changed();
  /// Writes the queue's auto-placed / reviewed states beside its photos (queue_state_file.h).
  void keep_queue_states();
  void queue_auto_placed(std::size_t index, const std::filesystem::path& photo, const Shape& points);
  void start_new_face();

  std::unique_ptr<gl::WarpRenderer> warp_;
  std::unique_ptr<gl::OverlayRenderer> overlay_;
  std::vector<KeyEvent> key_queue_;
  std::vector<KeyEvent> keys_;
  bool had_keys_ = false;
  std::optional<Editable> session_before_;
  int frame_start_training_revision_ = 0;
  std::deque<std::pair<std::string, std::string>> script_;
  int script_wait_frames_ = 0;
  bool script_waits_for_job_ = false;  ///< "wait-job" in a script
  int frame_index_ = 0;
  std::string screenshot_path_;
  bool exit_now_ = false;
  double last_frame_time_ = 0.0;
  double last_window_cpu_ = -1.0;  ///< the frame log's CPU clock at the last frame (seconds; -1 none yet)
  double last_ui_cpu_ = -1.0;      ///< the UI thread's own CPU clock then (seconds)
  double last_ui_delay_ = -1.0;    ///< its schedstat run delay then (seconds)
  std::chrono::steady_clock::time_point ui_start_{};  ///< begin_frame's clock, for the frame log's ui column
  std::unique_ptr<FrameLog> frame_log_;
  QueueStateFile queue_states_;  ///< the queue's auto-placed / reviewed states on disk
  /// "Save all" in the quit question (continue_saving_to_quit): the document being saved.
  enum class QuitSave { none, face, training, model };
  bool saving_to_quit_ = false;
  QuitSave quit_step_ = QuitSave::none;
};

}  // namespace mien::gui
