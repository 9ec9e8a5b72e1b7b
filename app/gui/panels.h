#pragma once
// The four jobs of the window, each a small struct with a side panel (tools) and a
// main area (images). Buttons and menus run App's commands; direct manipulation
// (dragging points and sliders, ticking display options) edits app.state in place and
// records the undo step itself (App::record, undo_guard).

#include <functional>
#include <memory>
#include <string>

#include <imgui.h>

#include "gui/image_panel.h"
#include "gui/sample_summary.h"
#include "mien/model.h"
#include "mien/types.h"

namespace mien::gui {

class App;
struct Editable;

/// Guided placement of the FCPs on the open photo.
struct AnnotatePanel {
  ImagePanel image;
  int press_point = -1;       ///< point under the cursor when the left button went down
  ImVec2 press_pos{0, 0};
  bool pressed = false;
  bool dragging = false;
  Vec2 drag_grab{0, 0};       ///< point minus cursor (image pixels) at grab time
  // The automatic zoom to a crowded region (View > Zoom to crowded points): decided
  // when the next point changes, so the user's own zoom and pan in between stay.
  int zoom_for_next = -2;     ///< the next point the zoom was last decided for
  int zoom_for_photo = -1;    ///< ... on this photo (image_revision)
  bool auto_zoomed = false;   ///< the view is zoomed by it (fit again on leaving the region)
  std::string zoomed_group;   ///< the schema group it zoomed to ("mouth")
  void draw_side(App& app);
  void draw_main(App& app, ImVec2 size);
  void auto_zoom(App& app);
};

/// Training set: subjects, photos, labels; training and model files.
struct TrainPanel {
  // The documented defaults (docs/app.md): the additive model, sigma by leave-one-out,
  // and photos that share a label averaged (as `mien train --average-duplicates`).
  std::string kind = model_kind::additive;
  bool automatic_sigma = true;
  float sigma = 1.0f;
  bool average_duplicates = true;
  std::string last_error;
  SampleSummaryCache sample_summary;  ///< the sigma range and duplicate groups, kept between frames
  /// Trains on the open set; `kind` overrides the chosen kind when non-empty.
  /// Problems are shown as messages.
  void train(App& app, const std::string& kind);
  void draw_side(App& app);
  void draw_main(App& app, ImVec2 size);
};

/// Six sliders, presets, neutral | synthesized, overlays, animation, export.
struct MixPanel {
  ImagePanel neutral;
  ImagePanel synthesized;
  void draw_side(App& app);
  void draw_main(App& app, ImVec2 size);
  /// The emotion currently shown (sliders scaled by the animation).
  static EmotionVector shown_emotion(const App& app);
};

class TeachView;

/// The method as six steps (teach_view.h): step list, sliders and the step's controls
/// at the side, the page in the main area; PgUp/PgDn step through it.
struct TeachPanel {
  TeachPanel();
  ~TeachPanel();
  std::unique_ptr<TeachView> view;
  /// teach.next / teach.previous / teach.step N / teach.presenter / teach.export PNG, and their keys.
  void register_commands(App& app);
  void draw_side(App& app);
  void draw_main(App& app, ImVec2 size);
  /// True while the page animates (the app keeps drawing frames).
  bool busy(double now) const;
  /// Writes the current step as a PNG (the page alone, as on screen).
  void export_png(App& app, const std::string& path);
};

/// The schematic face of the guided placement, `next` lit. Size in screen points.
void draw_schematic_face(const App& app, int next, ImVec2 size);

/// After an ImGui widget that edits app.state.edit: one drag or typing session = one undo
/// step. `revert` undoes what the widget changed in this frame (App::edit_session).
void undo_guard(App& app, const std::string& label, const std::function<void(Editable&)>& revert);

/// The six emotion sliders (paper order) over the shared slider state, one undo step
/// per drag; `layout_prefix` names them for --print-layout ("mix.slider.").
void draw_emotion_sliders(App& app, const std::string& layout_prefix);

/// Under the sliders: the emotions the current model moves nothing for (model_reach.h),
/// so a slider that does nothing says why; nothing when every emotion moves the face.
void draw_inert_emotions_note(App& app);

}  // namespace mien::gui
