// App: the commands table. Each command is declared once, here, with its menu label, its
// shortcuts (the menus print them and the key dispatch reads them: commands.h) and what
// it does; the menus, the keys and --exec scripts all run commands by name. A command
// given an argument acts on it directly (scripts, tests); without one it asks with the
// file dialog where it needs a file.
#include <sstream>
#include <system_error>

#include "detect/landmark_detector.h"
#include "gui/app.h"
#include "gui/presets.h"
#include "mien/defaults.h"
#include "mien/emotion.h"
#include "mien/error.h"
#include "mien/paths.h"

namespace mien::gui {
namespace fs = std::filesystem;
namespace {

using Run = std::function<void(const std::string&)>;
using Enabled = std::function<bool()>;

constexpr Shortcut key(int k) { return {k, false, false}; }
constexpr Shortcut ctrl(int k) { return {k, true, false}; }
constexpr Shortcut ctrl_shift(int k) { return {k, true, true}; }

const std::vector<std::string> kPhotoExtensions = {".png", ".jpg", ".jpeg"};
const std::vector<std::string> kOpenExtensions = {".png", ".jpg", ".jpeg", ".json", ".pts", ".tem"};

}  // namespace

void App::register_commands() {
  auto add = [this](std::string name, std::string label, std::vector<Shortcut> shortcuts, Run run,
                    Enabled enabled = {}) {
    commands.add({std::move(name), std::move(label), std::move(shortcuts), std::move(run), std::move(enabled)});
  };
  /// A command on a file: `act` on the argument when given, else on the file the dialog picks.
  auto with_file = [this](std::string title, FileDialog::Mode mode, std::vector<std::string> extensions,
                          std::function<void(const fs::path&)> act, std::function<std::string()> suggested = {}) {
    return [this, title, mode, extensions, act, suggested](const std::string& arg) {
      if (!arg.empty()) return act(arg);
      dialog.open(title, mode, extensions, dialog_dir(), act, suggested ? suggested() : std::string());
    };
  };
  const Enabled has_face = [this] { return state.face.has_image(); };
  const Enabled face_complete = [this] { return state.face_complete(); };
  const Enabled can_synthesize = [this] { return state.face_complete() && state.model.model != nullptr; };
  const Enabled has_training = [this] { return state.training_doc.loaded; };
  const auto stem = [this](const std::string& suffix) {
    return [this, suffix] { return state.face.image_path.stem().string() + suffix; };
  };
  const auto open = [this](const fs::path& p) { open_path(p); };

  // ---- File
  add("file.open", "Open...", {ctrl(GLFW_KEY_O)}, with_file("Open", FileDialog::Mode::open, kOpenExtensions, open));
  add("file.save", "Save", {ctrl(GLFW_KEY_S)}, [this](const std::string&) { save_current_view(); },
      [this] { return state.face.has_image() || state.training_doc.loaded; });
  add("file.save-as", "Save annotation as...", {ctrl_shift(GLFW_KEY_S)},
      with_file("Save annotation as", FileDialog::Mode::save, {".json"}, [this](const fs::path& p) { save_face_as(p); },
                stem(".fcp.json")),
      has_face);
  add("file.import-points", "Import points (.pts/.tem/.json)...", {},
      with_file("Import points", FileDialog::Mode::open, {".pts", ".tem", ".json"},
                [this](const fs::path& p) { import_points_file(p); }),
      has_face);
  for (const std::string ext : {".pts", ".tem"})
    add("file.export-" + ext.substr(1), "Export " + ext + "...", {},
        with_file("Export points", FileDialog::Mode::save, {ext}, [this](const fs::path& p) { export_points(p); },
                  stem(ext)),
        face_complete);
  add("file.quit", "Quit", {ctrl(GLFW_KEY_Q)}, [this](const std::string&) { on_close_requested(); });
  add("file.quit-discard", "Quit without saving", {}, [this](const std::string&) {
    remove_autosave();
    exit_now_ = true;
  });
  add("file.clear-recent", "Clear recent files", {}, [this](const std::string&) { state.recent.clear(); });

  // ---- Edit
  add("edit.undo", "Undo", {ctrl(GLFW_KEY_Z)}, [this](const std::string&) {
    const std::string label = state.undo.can_undo() ? state.undo.undo_label() : "";
    if (state.undo.undo(state.edit)) {
      state.annotate.replace = -1;
      state.messages.info("undid " + label);
    }
  }, [this] { return state.undo.can_undo(); });
  add("edit.redo", "Redo", {ctrl_shift(GLFW_KEY_Z), ctrl(GLFW_KEY_Y)}, [this](const std::string&) {
    const std::string label = state.undo.can_redo() ? state.undo.redo_label() : "";
    if (state.undo.redo(state.edit)) state.messages.info("redid " + label);
  }, [this] { return state.undo.can_redo(); });
  add("edit.remove-last-point", "Remove last point", {key(GLFW_KEY_BACKSPACE)}, [this](const std::string&) {
    record("remove point " + std::to_string(state.edit.points.size() - 1));
    state.edit.points.pop_back();
    state.annotate.selected = -1;
    points_changed();
  }, [this] { return !state.edit.points.empty(); });
  add("edit.replace-selected", "Re-place selected point", {key(GLFW_KEY_R)},
      [this](const std::string&) { state.annotate.replace = state.annotate.selected; },
      [this] { return state.annotate.selected >= 0; });
  add("edit.clear-points", "Clear all points", {}, [this](const std::string&) {
    record("clear points");
    state.edit.points.clear();
    state.annotate = {};
    points_changed();
  }, [this] { return !state.edit.points.empty(); });
  // The paper's future work: dlib places all 30 points; the user then corrects them.
  // Runs as a background job (app_jobs.cpp): a large photo takes seconds; the result is one undo step.
  // Over placed points it asks first (a walk-through lost a corrected face to Ctrl+D
  // unawares); "edit.auto-place replace" (scripts) replaces without asking.
  add("edit.auto-place", "Auto-place all points (dlib)", {ctrl(GLFW_KEY_D)}, [this](const std::string& arg) {
    if (arg != "replace" && !state.edit.points.empty()) {
      auto_place_prompt = true;
      return;
    }
    auto_place_in_background();
  }, [this] { return state.face.has_image() && detect::detection_available(); });

  // ---- View
  const std::pair<View, int> views[] = {
      {View::annotate, GLFW_KEY_F1}, {View::train, GLFW_KEY_F2}, {View::mix, GLFW_KEY_F3}, {View::teach, GLFW_KEY_F4}};
  for (const auto& [v, f_key] : views) {
    std::string label = view_name(v);
    label[0] = static_cast<char>(label[0] - 'a' + 'A');
    add(std::string("view.") + view_name(v), label, {key(f_key)}, [this, v = v](const std::string&) { state.view = v; });
  }
  add("view.fit", "Fit to window", {key(GLFW_KEY_F)}, [this](const std::string&) { fit_views(); });
  add("view.toggle-neutral", "Toggle neutral / synthesized", {key(GLFW_KEY_TAB)}, [this](const std::string&) {
    state.mix.layout = state.mix.layout == MixLayout::synthesized ? MixLayout::neutral : MixLayout::synthesized;
  });
  add("view.side-by-side", "Side by side", {},
      [this](const std::string&) { state.mix.layout = MixLayout::side_by_side; });
  add("view.points", "Show points", {}, [this](const std::string&) { state.mix.show_points = !state.mix.show_points; });
  add("view.mesh", "Show mesh", {}, [this](const std::string&) { state.mix.show_mesh = !state.mix.show_mesh; });
  add("view.arrows", "Show arrows", {}, [this](const std::string&) { state.mix.show_arrows = !state.mix.show_arrows; });
  add("view.point-numbers", "Point numbers", {},
      [this](const std::string&) { state.point_display.numbers = !state.point_display.numbers; });
  add("view.contours", "Contour lines", {},
      [this](const std::string&) { state.point_display.contours = !state.point_display.contours; });
  add("view.auto-zoom", "Zoom to crowded points while placing", {},
      [this](const std::string&) { state.point_display.auto_zoom = !state.point_display.auto_zoom; });
  add("view.side-panel", "Side panel", {ctrl(GLFW_KEY_B)},
      [this](const std::string&) { state.side.collapsed = !state.side.collapsed; });

  // ---- Mix
  add("mix.reset", "Neutral (all sliders 0)", {key(GLFW_KEY_0)}, [this](const std::string&) {
    record("reset sliders");
    state.edit.mix = {};
  });
  add("mix.set", "Set sliders (happy=1,sad=0.5)", {}, [this](const std::string& arg) {
    try {
      const EmotionVector e = parse_emotion(arg);  // the CLI's --emotion rule: names, numbers, range
      record("set sliders");
      state.edit.mix = e;
    } catch (const Error& e) {
      state.messages.error(std::string("mix.set: ") + e.what());
    }
  });
  add("mix.warp", "Warp (triangles | smooth)", {}, [this](const std::string& arg) {
    try {
      state.mix.warp = parse_warp_mode(arg);  // the CLI's --warp names
    } catch (const Error& e) {
      state.messages.error(std::string("mix.warp: ") + e.what());
    }
  });
  for (const Preset& p : figure2_presets())
    add("mix.preset." + p.id, p.label, {}, [this, p](const std::string&) {
      record("preset " + p.label);
      state.edit.mix = p.emotion;
    });
  add("mix.play", "Play neutral -> sliders", {key(GLFW_KEY_P)}, [this](const std::string&) {
    state.mix.playing = true;
    state.mix.play_started = now;
    state.mix.play_t = 0.0;
  });
  add("mix.export-frame", "Export frame as PNG...", {ctrl(GLFW_KEY_E)},
      with_file("Export frame", FileDialog::Mode::save, {".png"}, [this](const fs::path& p) { export_frame(p); },
                stem("_mix.png")),
      can_synthesize);
  add("mix.export-animation", "Export animation (PNG sequence)...", {},
      with_file("Export animation into folder", FileDialog::Mode::folder, {},
                [this](const fs::path& p) { export_animation(p); }),
      can_synthesize);

  // ---- Train
  add("train.new", "New training set", {}, [this](const std::string&) {
    record("new training set");
    state.edit.training = TrainingSet{};
    state.edit.training.description = "new training set";
    state.training_doc = TrainingDocument{};
    state.training_doc.loaded = true;
    state.training_doc.saved_revision = -1;
    training_changed();
    state.view = View::train;
  });
  add("train.open", "Open training set...", {}, with_file("Open training set", FileDialog::Mode::open, {".json"}, open));
  add("train.open-default", "Open bundled training set", {},
      [this](const std::string&) { open_path(asset_path(kDefaultTrainingSet)); });
  add("train.add-subject", "Add subject (neutral photo)...", {},
      with_file("Add subject: neutral photo", FileDialog::Mode::open, kPhotoExtensions,
                [this](const fs::path& p) { add_training_subject(p); }));
  add("train.add-expressive", "Add expressive photo to the last subject...", {},
      with_file("Add expressive photo", FileDialog::Mode::open, kPhotoExtensions,
                [this](const fs::path& p) {
                  add_expressive_photo(static_cast<int>(state.edit.training.subjects.size()) - 1, p);
                }),
      [this] { return !state.edit.training.subjects.empty(); });
  add("train.save-as", "Save training set as...", {},
      with_file("Save training set", FileDialog::Mode::save, {".json"},
                [this](const fs::path& p) { save_training_as(p); }, [] { return std::string("training.json"); }),
      has_training);
  // "S E happy=1": label subject S's expressive photo E (0-based) as the CLI's
  // --emotion text says (scripts and tests; the Train view's sliders do the same).
  add("train.label", "Label an expressive photo (S E happy=1)", {}, [this](const std::string& arg) {
    try {
      std::istringstream in(arg);
      int subject = -1, entry = -1;
      std::string text;
      in >> subject >> entry >> text;
      auto& subjects = state.edit.training.subjects;
      if (text.empty()) throw Error("expected 'SUBJECT ENTRY EMOTION', e.g. '0 0 happy=1', got '" + arg + "'");
      if (subject < 0 || subject >= static_cast<int>(subjects.size()) || entry < 0 ||
          entry >= static_cast<int>(subjects[static_cast<std::size_t>(subject)].expressive.size()))
        throw Error("there is no expressive photo " + std::to_string(entry) + " of subject " + std::to_string(subject));
      const EmotionVector e = parse_emotion(text);  // kLabelRange is kEmotionRange from 0 up: the same rule
      record("label photo");
      ExpressiveEntry& photo = subjects[static_cast<std::size_t>(subject)].expressive[static_cast<std::size_t>(entry)];
      photo.emotion = e;
      photo.labelled = true;
      training_changed();
    } catch (const std::exception& e) {
      state.messages.error(std::string("train.label: ") + e.what());
    }
  }, has_training);
  add("train.run", "Train model", {}, [this](const std::string& arg) { train_panel.train(*this, arg); }, has_training);
  add("model.load", "Load model...", {},
      with_file("Load model", FileDialog::Mode::open, {".json"}, [this](const fs::path& p) { load_model_file(p); }));
  add("model.save", "Save model...", {},
      with_file("Save model", FileDialog::Mode::save, {".json"}, [this](const fs::path& p) { save_model_as(p); },
                [this] { return state.model.model->kind() + ".json"; }),
      [this] { return state.model.model != nullptr; });
  // The bundled models, one menu item each (no path to type): the default first.
  for (const std::string kind : {"", "rbn1", "rbn2"}) {
    const std::string file = kind.empty() ? std::string(kDefaultModel) : "models/" + kind + ".json";
    const std::string shown = fs::path(file).stem().string();
    add(kind.empty() ? "model.use-bundled" : "model.use-bundled-" + kind,
        kind.empty() ? "Use bundled model (" + shown + ", the default)" : "Use bundled " + shown + " model", {},
        [this, file](const std::string&) {
          if (state.model.unsaved) state.messages.info("the trained model was replaced without being saved");
          load_model_file(asset_path(file));
          if (state.model.model) state.model.label = fs::path(file).filename().string() + " (bundled)";
        });
  }
  add("app.screenshot", "Screenshot of the window", {}, [this](const std::string& arg) {
    screenshot_path_ = arg.empty() ? "mien-screenshot.png" : arg;
  });
  register_queue_commands();  // app_queue.cpp: queue.*
  teach_panel.register_commands(*this);  // teach.next / previous / step / presenter / export
}

}  // namespace mien::gui
