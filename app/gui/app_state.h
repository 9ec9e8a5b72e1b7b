#pragma once
// The app's state in one owned struct (Polyscope's Context habit): documents, what
// undo covers, the model, view settings and messages. Menus, keys and scripts change
// it through the commands (app_commands.cpp); the panels also edit it in place for
// direct manipulation (dragging a point or a slider, ticking a display option), and
// record an undo step first wherever the change is one undo covers (Editable).

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gui/app_options.h"
#include "gui/queue_model.h"
#include "gui/recent_files.h"
#include "gui/side_panel.h"
#include "gui/undo_stack.h"
#include "mien/annotation.h"
#include "gui/journal_writer.h"
#include "mien/edit_journal.h"
#include "mien/image.h"
#include "mien/model.h"
#include "mien/schema.h"
#include "mien/synthesis.h"
#include "mien/training_set.h"

namespace mien::gui {

enum class View { annotate, train, mix, teach };
const char* view_name(View v);

/// Everything undo/redo covers. Small enough to snapshot whole (undo_stack.h).
struct Editable {
  Shape points;             ///< the open face's FCPs placed so far, pixels, schema order
  EmotionVector mix{};      ///< the six sliders, paper order
  TrainingSet training;     ///< subjects, labels, derived samples
  int training_revision = 0;  ///< bumped by every training-set edit (for the unsaved marker)
};

/// Where the open face came from and where Ctrl+S writes it.
struct FaceDocument {
  std::filesystem::path image_path;       ///< the photo (absolute)
  std::filesystem::path annotation_path;  ///< the .json Ctrl+S writes (absolute)
  Image image;                            ///< as loaded (1, 3 or 4 channels)
  Shape saved_points;                     ///< what is on disk: differs from Editable::points = unsaved
  int image_revision = 0;                 ///< bumped when `image` changes (renderer re-upload)
  /// For a very large photo, the reduced copy that is drawn (photo_preview.h): one of its
  /// pixels is display_factor x display_factor of `image`'s. Empty: `image` is drawn.
  Image display;
  int display_factor = 1;
  const Image& shown() const { return display.empty() ? image : display; }
  /// While a very large photo loads (app_jobs.cpp): its size from the header. `image` is
  /// still empty and `display` holds the quick preview (a JPEG decoded at 1/8), so the
  /// face is open, drawn and annotated in the photo's pixels before its pixels arrive.
  int loading_width = 0, loading_height = 0;
  bool loading() const { return image.empty() && loading_width > 0; }
  /// The photo's size in pixels (known from the header while it loads).
  int width() const { return loading() ? loading_width : image.width; }
  int height() const { return loading() ? loading_height : image.height; }
  /// When the face is a training-set photo: which one (subject index, entry index;
  /// entry -1 = the subject's neutral). Edits are mirrored into the set.
  int training_subject = -1;
  int training_entry = -1;
  /// A face is open (its full pixels, or its preview while they load).
  bool has_image() const { return !image.empty() || loading(); }
  bool linked_to_training() const { return training_subject >= 0; }
};

struct TrainingDocument {
  bool loaded = false;
  std::filesystem::path path;   ///< empty until saved once
  int saved_revision = 0;
};

/// The model that drives the sliders, and the last training report.
struct ModelSlot {
  std::unique_ptr<ExpressionModel> model;
  std::string label;                      ///< file name or "trained <kind>"
  std::optional<TrainReport> report;   ///< of the last training in this session
  std::vector<std::string> notes;
  std::size_t samples = 0;
  int revision = 0;                       ///< bumped whenever `model` is replaced
  bool unsaved = false;                   ///< trained in this session and not saved (quitting asks)
};

enum class MixLayout { side_by_side, synthesized, neutral };

struct MixSettings {
  MixLayout layout = MixLayout::side_by_side;
  bool show_points = false;
  bool show_mesh = false;
  bool show_arrows = true;
  bool show_foldovers = true;
  /// The paper's triangle warp or the smooth field (synthesis.h).
  WarpMode warp = kDefaultWarpMode;
  bool expression_texture = true;  ///< the folds and wrinkles over the warp (expression_texture.h)
  // Animation from neutral to the slider state.
  bool playing = false;
  double play_seconds = 1.5;
  double play_started = 0.0;   ///< glfwGetTime() at start
  double play_t = 1.0;         ///< 0 = neutral, 1 = slider state
  int export_frames = 25;
};

/// Messages: an error opens a modal; info goes to the status bar and the log.
struct Messages {
  std::vector<std::string> log;
  std::string pending_error;   ///< shown in a modal until dismissed
  std::string status;
  void info(std::string s);
  void error(std::string s);
};

/// Point numbers, contour lines (View menu; Annotate and Mix) and the automatic zoom
/// to a crowded region while placing (placement_guide.h).
struct PointDisplay {
  bool numbers = false;
  bool contours = false;
  bool auto_zoom = true;
};

struct AnnotateState {
  int selected = -1;       ///< selected point (arrow keys nudge it)
  int replace = -1;        ///< point to re-place with the next click, -1 = none
  int hovered = -1;
};

struct FrameStats {
  double last_frame_ms = 0.0;
  double warp_ms = 0.0;          ///< model + mesh + GPU warp of the last update
  double avg_ms = 0.0, max_ms = 0.0;  ///< over the last report window
  int frames_in_window = 0;
  double window_sum = 0.0, window_max = 0.0, window_start = 0.0;
  double warp_sum = 0.0;
  double cost_ms = 0.0;                    ///< last frame's cost (NewFrame .. swap)
  double cost_sum = 0.0, cost_max = 0.0;   ///< over warped frames of the report window
  double avg_cost_ms = 0.0, max_cost_ms = 0.0;
  int warp_count = 0;
  double last_warp_time = -1.0;  ///< the clock at the last frame that redrew the warp (-1: never)
  /// Set by work done inside a frame that is not drawing (an export): that frame is
  /// left out of the averages, which would otherwise report the export's seconds.
  bool exclude_frame = false;
};

/// What a face of the queue with no point yet starts from when it is opened.
enum class QueueStart { nothing, previous_face, auto_place };

struct AppState {
  AppOptions options;
  const Schema* schema = nullptr;
  View view = View::mix;
  Editable edit;
  UndoStack<Editable> undo;
  FaceDocument face;
  /// While the open face is an expressive photo of a training subject: that subject's
  /// neutral photo, which Mix and Teach warp (its points live in edit.training).
  FaceDocument subject_neutral;
  TrainingDocument training_doc;
  ModelSlot model;
  MixSettings mix;
  AnnotateState annotate;
  Messages messages;
  RecentFiles recent;
  FaceQueue queue;                ///< the faces being worked through (empty: one face at a time)
  QueueStart queue_start = QueueStart::nothing;
  Shape previous_face_points;     ///< the last face left in the queue (for QueueStart::previous_face)
  FrameStats stats;
  SidePanelLayout side;
  PointDisplay point_display;
  Shape schematic;                ///< template face for the guided-placement drawing (normalized to [0,1]^2)
  bool quit_requested = false;    ///< set by file.quit; the close dialog may cancel it
  std::string autosave_offer;     ///< unsaved work found for the opened face (a journal), to offer
  double last_autosave = 0.0;
  Shape last_autosaved_points;    ///< what the journal holds (the last recorded edit)
  /// The open face's edit journal (edit_journal.h), started by its first edit and
  /// written by its own thread (journal_writer.h).
  JournalWriter journal;

  bool face_dirty() const { return face.has_image() && edit.points != face.saved_points; }
  bool training_dirty() const {
    return training_doc.loaded && edit.training_revision != training_doc.saved_revision;
  }
  bool dirty() const { return face_dirty() || training_dirty() || model.unsaved; }
  bool face_complete() const { return schema && edit.points.size() == schema->size(); }
  /// What Mix and Teach warp: the subject's neutral while an expressive training photo
  /// is open (whatever was annotated last, the neutral is what an expression is made
  /// from), else the open face. Its points: the neutral's in the training set, or the
  /// open face's being edited.
  const FaceDocument& mix_face() const;
  const Shape& mix_points() const;
  bool mix_complete() const { return schema && mix_points().size() == schema->size(); }
  /// The point the next click places (-1 when the face is complete and nothing is re-placed).
  int next_point() const;
};

}  // namespace mien::gui
