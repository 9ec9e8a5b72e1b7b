#include "gui/app.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "cli/common.h"
#include "detect/landmark_detector.h"
#include "gui/documents.h"
#include "gui/presets.h"
#include "mien/error.h"
#include "mien/paths.h"

namespace mien::gui {
namespace fs = std::filesystem;

const char* view_name(View v) {
  switch (v) {
    case View::annotate: return "annotate";
    case View::train: return "train";
    case View::mix: return "mix";
    case View::teach: return "teach";
  }
  return "?";
}

void Messages::info(std::string m) {
  status = m;
  log.push_back(std::move(m));
}

void Messages::error(std::string m) {
  log.push_back("error: " + m);
  status = "error: " + m;
  pending_error += (pending_error.empty() ? "" : "\n") + m;  // several problems at once: all shown
}

int AppState::next_point() const {
  if (!schema || !face.has_image()) return -1;
  if (annotate.replace >= 0) return annotate.replace;
  return edit.points.size() < schema->size() ? static_cast<int>(edit.points.size()) : -1;
}

namespace {

bool program_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::string p = path;
  std::size_t start = 0;
  while (start <= p.size()) {
    auto end = p.find(':', start);
    if (end == std::string::npos) end = p.size();
    std::error_code ec;
    const fs::path candidate = fs::path(p.substr(start, end - start)) / name;
    if (!candidate.empty() && fs::exists(candidate, ec)) return true;
    start = end + 1;
  }
  return false;
}

/// The bundled face's points scaled into [0,1]^2: the template of the schematic face.
Shape load_schematic() {
  try {
    Annotation a = read_annotation(asset_path(cli::kDefaultFacePoints));
    if (a.points.empty()) return {};
    Vec2 lo = a.points[0], hi = a.points[0];
    for (const Vec2& p : a.points) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    const double side = std::max(hi.x - lo.x, hi.y - lo.y);
    if (side <= 0) return {};
    Shape out;
    for (const Vec2& p : a.points)
      out.push_back(Vec2(0.5 + (p.x - (lo.x + hi.x) / 2) / side, 0.5 + (p.y - (lo.y + hi.y) / 2) / side));
    return out;
  } catch (const std::exception&) {
    return {};  // no schematic: the panel still names the next point
  }
}

}  // namespace

App::App(AppOptions options, GLFWwindow* window) : layout(options.layout_file), window_(window) {
  s.options = std::move(options);
  s.schema = &Schema::fcp30();
  warp = std::make_unique<gl::WarpRenderer>();
  overlay = std::make_unique<gl::OverlayRenderer>();
  ffmpeg_available = program_on_path("ffmpeg");
  s.schematic = load_schematic();
  register_commands();

  if (s.options.files.empty() && !s.options.no_default_face) {
    open_path(asset_path(cli::kDefaultFace));
  }
  for (const std::string& f : s.options.files) open_path(f);
  if (!s.model.model) {
    try {
      s.model.model = load_model(asset_path(cli::kDefaultModel));
      s.model.label = std::filesystem::path(cli::kDefaultModel).filename().string() + " (bundled)";
      ++s.model.revision;
    } catch (const std::exception& e) {
      s.messages.info(std::string("no default model: ") + e.what());
    }
  }
  if (!s.options.start_view.empty()) {
    bool known = false;
    for (View v : {View::annotate, View::train, View::mix, View::teach})
      if (s.options.start_view == view_name(v)) {
        s.view = v;
        known = true;
      }
    if (!known) s.messages.error("--view: unknown view '" + s.options.start_view + "' (annotate, train, mix, teach)");
  }
  for (auto& step : split_script(s.options.exec)) script_.push_back(step);
  s.undo.clear();  // opening files is not an edit
  last_frame_time_ = glfwGetTime();
  s.stats.window_start = last_frame_time_;
}

App::~App() = default;

std::string App::title() const {
  std::string name = "mien";
  if (s.face.has_image()) name = s.face.image_path.filename().string() + (s.face_dirty() ? " *" : "") + " - mien";
  if (s.training_dirty()) name += " (training set *)";
  return name;
}

fs::path App::dialog_dir() const {
  if (s.face.has_image() && !is_bundled(s.face.image_path)) return s.face.image_path.parent_path();
  std::error_code ec;
  return fs::current_path(ec);
}

// ---------------------------------------------------------------- edits

void App::record(const std::string& label) { s.undo.push(s.edit, label); }

void App::points_changed() {
  if (!s.face.linked_to_training()) return;
  auto& subjects = s.edit.training.subjects;
  if (s.face.training_subject >= static_cast<int>(subjects.size())) return;
  Subject& subject = subjects[static_cast<std::size_t>(s.face.training_subject)];
  if (s.face.training_entry < 0) subject.neutral.points = s.edit.points;
  else if (s.face.training_entry < static_cast<int>(subject.expressive.size()))
    subject.expressive[static_cast<std::size_t>(s.face.training_entry)].annotation.points = s.edit.points;
  training_changed();
}

void App::undo_guard(const std::string& label) {
  // The widget may already have changed the value in the frame it was activated in,
  // so the state before the edit is the one from the start of this frame.
  if (ImGui::IsItemActivated()) guard_before_ = frame_start_edit_;
  if (ImGui::IsItemDeactivatedAfterEdit() && guard_before_) {
    s.undo.push(std::move(*guard_before_), label);
    guard_before_.reset();
  } else if (ImGui::IsItemDeactivated()) {
    guard_before_.reset();
  }
}

// ---------------------------------------------------------------- files

void App::open_face(LoadedFace loaded) {
  s.face = std::move(loaded.doc);
  static int image_revisions = 0;
  s.face.image_revision = ++image_revisions;
  s.edit.points = loaded.points;
  s.annotate = {};
  annotate_panel.image.view.fit_pending = true;
  mix_panel.neutral.view.fit_pending = true;
  mix_panel.synthesized.view.fit_pending = true;
  teach_panel.image.view.fit_pending = true;
  s.last_autosaved_points = s.edit.points;
  s.autosave_offer.clear();
  if (!loaded.autosave.empty() && s.options.autosave_prompt) s.autosave_offer = loaded.autosave.string();
  s.view = s.face_complete() ? (s.view == View::annotate || s.view == View::train ? View::mix : s.view)
                             : View::annotate;
  s.messages.info("opened " + s.face.image_path.filename().string() + " (" + std::to_string(s.edit.points.size()) +
                  "/" + std::to_string(s.schema->size()) + " points)");
}

void App::open_path(const fs::path& path) {
  try {
    switch (classify_file(path)) {
      case FileKind::photo: {
        LoadedFace loaded = load_face_from_photo(path, *s.schema);
        open_face(std::move(loaded));
        break;
      }
      case FileKind::annotation: {
        LoadedFace loaded = load_face_from_annotation(path, *s.schema);
        open_face(std::move(loaded));
        break;
      }
      case FileKind::point_file: {
        // A point file on its own opens the photo beside it with the same stem.
        fs::path photo;
        for (const char* ext : {".png", ".jpg", ".jpeg", ".PNG", ".JPG"}) {
          fs::path candidate = path;
          candidate.replace_extension(ext);
          std::error_code ec;
          if (fs::exists(candidate, ec)) {
            photo = candidate;
            break;
          }
        }
        if (photo.empty()) throw FileError(path.string(), "no photo with the same name beside it to annotate");
        LoadedFace loaded = load_face_from_photo(photo, *s.schema);
        loaded.points = import_points(path, *s.schema);
        open_face(std::move(loaded));
        break;
      }
      case FileKind::training_set: {
        TrainingSet set = read_training_set(path, *s.schema);
        s.edit.training = std::move(set);
        s.training_doc.loaded = true;
        std::error_code ec;
        s.training_doc.path = fs::absolute(path, ec);
        s.training_doc.saved_revision = ++s.edit.training_revision;
        s.view = View::train;
        s.messages.info("opened training set " + path.filename().string());
        break;
      }
      case FileKind::model: {
        load_model_file(path);
        return;
      }
      case FileKind::unknown:
        throw FileError(path.string(), "not a photo (.png, .jpg), annotation (.json, .pts, .tem), training set or model");
    }
    if (!is_bundled(path)) {
      if (std::string problem = s.recent.add(path); !problem.empty()) s.messages.info(problem);
    }
  } catch (const std::exception& e) {
    s.messages.error(e.what());
  }
}

void App::load_model_file(const fs::path& path) {
  try {
    s.model.model = load_model(path);
    s.model.label = path.filename().string();
    s.model.report.reset();
    s.model.notes.clear();
    ++s.model.revision;
    s.messages.info("model " + path.filename().string() + " (" + s.model.model->kind() + ") loaded");
    if (!is_bundled(path)) s.recent.add(path);
  } catch (const std::exception& e) {
    s.messages.error(e.what());
  }
}

void App::new_model(TrainResult result) {
  s.model.model = std::move(result.model);
  s.model.label = "trained " + s.model.model->kind() + " (unsaved)";
  s.model.report = result.report;
  s.model.notes = result.notes;
  s.model.samples = result.samples;
  ++s.model.revision;
}

void App::remove_autosave() {
  if (!s.face.has_image()) return;
  std::error_code ec;
  fs::remove(autosave_path_for(s.face.annotation_path), ec);
}

void App::save_face_as(const fs::path& path) {
  try {
    fs::path target = path;
    if (target.extension() != ".json") target += ".json";
    save_face_annotation(target, s.face.image_path, s.edit.points);
    remove_autosave();
    s.face.annotation_path = fs::absolute(target);
    s.face.saved_points = s.edit.points;
    s.recent.add(target);
    s.messages.info("saved " + target.string());
  } catch (const std::exception& e) {
    s.messages.error(e.what());
  }
}

void App::save_training_as(const fs::path& path) {
  try {
    write_training_set(path, s.edit.training, true);
    s.training_doc.path = fs::absolute(path);
    s.training_doc.saved_revision = s.edit.training_revision;
    s.recent.add(path);
    s.messages.info("saved training set " + path.string());
  } catch (const std::exception& e) {
    s.messages.error(e.what());
  }
}

bool App::save_all() {
  bool all_saved = true;
  if (s.face.has_image()) {
    if (is_bundled(s.face.annotation_path) || s.face.annotation_path.empty()) {
      if (s.face_dirty()) {
        commands.run("file.save-as");
        all_saved = false;
      }
    } else {
      try {
        save_face_annotation(s.face.annotation_path, s.face.image_path, s.edit.points);
        remove_autosave();
        s.face.saved_points = s.edit.points;
        s.messages.info("saved " + s.face.annotation_path.string());
      } catch (const std::exception& e) {
        s.messages.error(e.what());
        all_saved = false;
      }
    }
  }
  if (s.training_dirty()) {
    if (s.training_doc.path.empty() || is_bundled(s.training_doc.path)) {
      dialog.open("Save training set", FileDialog::Mode::save, {".json"}, dialog_dir(),
                  [this](const fs::path& p) { save_training_as(p); }, "training.json");
      all_saved = false;
    } else {
      save_training_as(s.training_doc.path);
      all_saved = all_saved && !s.training_dirty();
    }
  }
  return all_saved && !s.dirty();
}

void App::export_frame(const fs::path& path) {
  try {
    if (!live.update(*warp, s.face, s.edit.points, s.model, MixPanel::shown_emotion(*this), false))
      throw Error("nothing to export: " + live.problem());
    save_png(path, warp->read_back());
    s.messages.info("exported " + path.string());
  } catch (const std::exception& e) {
    s.messages.error(e.what());
  }
}

void App::export_animation(const fs::path& folder) {
  try {
    if (!s.face_complete() || !s.model.model) throw Error("nothing to animate: the face needs 30 points and a model");
    fs::create_directories(folder);
    const int frames = std::max(2, s.mix.export_frames);
    for (int k = 0; k < frames; ++k) {
      const double t = static_cast<double>(k) / (frames - 1);
      EmotionVector e{};
      for (std::size_t i = 0; i < kEmotionCount; ++i) e[i] = s.edit.mix[i] * t;
      if (!live.update(*warp, s.face, s.edit.points, s.model, e, false)) throw Error(live.problem());
      char name[32];
      std::snprintf(name, sizeof name, "frame_%03d.png", k);
      save_png(folder / name, warp->read_back());
    }
    std::string done = "exported " + std::to_string(frames) + " frames to " + folder.string();
    if (ffmpeg_available) {
      // GIF with a palette made from the frames themselves (ffmpeg's default palette
      // bands skin badly), and an H.264 MP4 (even sides, yuv420p: what players accept).
      const std::string input = "ffmpeg -y -loglevel error -framerate 25 -i '" + (folder / "frame_%03d.png").string() + "' ";
      const std::string gif = input + "-vf 'split[a][b];[a]palettegen[p];[b][p]paletteuse' '" +
                              (folder / "animation.gif").string() + "'";
      const std::string mp4 = input + "-vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' -pix_fmt yuv420p '" +
                              (folder / "animation.mp4").string() + "'";
      done += std::system(gif.c_str()) == 0 ? ", animation.gif" : " (ffmpeg failed to make the GIF)";
      done += std::system(mp4.c_str()) == 0 ? " and animation.mp4" : " (ffmpeg failed to make the MP4)";
    } else {
      done += " (no GIF/video: ffmpeg is not on PATH)";
    }
    s.messages.info(done);
  } catch (const std::exception& e) {
    s.messages.error(e.what());
  }
}

void App::open_training_photo(int subject_index, int entry) {
  auto& subjects = s.edit.training.subjects;
  if (subject_index < 0 || subject_index >= static_cast<int>(subjects.size())) return;
  const Subject& subject = subjects[static_cast<std::size_t>(subject_index)];
  const fs::path base = s.training_doc.path.empty() ? fs::current_path() : s.training_doc.path.parent_path();
  const Annotation& a = entry < 0 ? subject.neutral : subject.expressive[static_cast<std::size_t>(entry)].annotation;
  const fs::path rel = entry < 0 ? subject.neutral_path : subject.expressive[static_cast<std::size_t>(entry)].annotation_path;
  try {
    const fs::path annotation = rel.empty() ? fs::path() : (rel.is_absolute() ? rel : base / rel);
    fs::path image = a.image;
    if (!image.empty() && !image.is_absolute())
      image = (annotation.empty() ? base : annotation.parent_path()) / image;
    if (image.empty()) throw FileError(annotation.string(), "names no photo");
    LoadedFace loaded;
    loaded.doc.image_path = image.lexically_normal();
    loaded.doc.image = load_image(loaded.doc.image_path);
    loaded.doc.annotation_path = annotation.empty() ? annotation_path_for(loaded.doc.image_path) : annotation;
    loaded.points = a.points;
    std::error_code ec;
    loaded.doc.saved_points = fs::exists(loaded.doc.annotation_path, ec) ? a.points : Shape{};
    loaded.doc.training_subject = subject_index;
    loaded.doc.training_entry = entry;
    open_face(std::move(loaded));
    s.view = View::annotate;
  } catch (const std::exception& e) {
    s.messages.error(e.what());
  }
}

void App::add_training_subject(const fs::path& photo) {
  try {
    LoadedFace face = load_face_from_photo(photo, *s.schema);  // validates the photo
    Subject subject;
    subject.id = photo.stem().string();
    subject.neutral_path = face.doc.annotation_path;
    subject.neutral.points = face.points;
    subject.neutral.image = photo.filename();
    record("add subject " + subject.id);
    if (!s.training_doc.loaded) {
      s.training_doc = TrainingDocument{};
      s.training_doc.loaded = true;
      s.training_doc.saved_revision = -1;
    }
    s.edit.training.subjects.push_back(std::move(subject));
    training_changed();
  } catch (const std::exception& e) {
    s.messages.error(e.what());
  }
}

void App::add_expressive_photo(int subject, const fs::path& photo) {
  try {
    if (subject < 0 || subject >= static_cast<int>(s.edit.training.subjects.size()))
      throw Error("add an expressive photo: there is no subject " + std::to_string(subject));
    LoadedFace face = load_face_from_photo(photo, *s.schema);
    ExpressiveEntry entry;
    entry.annotation_path = face.doc.annotation_path;
    entry.annotation.points = face.points;
    entry.annotation.image = photo.filename();
    record("add expressive photo " + photo.filename().string());
    s.edit.training.subjects[static_cast<std::size_t>(subject)].expressive.push_back(std::move(entry));
    training_changed();
  } catch (const std::exception& e) {
    s.messages.error(e.what());
  }
}

void App::on_drop(const std::vector<std::string>& paths) {
  for (const auto& p : paths) open_path(p);
}

// ---------------------------------------------------------------- commands

void App::set_view(View v) { s.view = v; }

void App::register_commands() {
  auto add = [this](std::string name, std::string label, std::string shortcut, std::function<void(const std::string&)> run,
                    std::function<bool()> enabled = {}) {
    commands.add({std::move(name), std::move(label), std::move(shortcut), std::move(run), std::move(enabled)});
  };
  auto has_face = [this] { return s.face.has_image(); };
  auto open_exts = std::vector<std::string>{".png", ".jpg", ".jpeg", ".json", ".pts", ".tem"};

  add("file.open", "Open...", "Ctrl+O", [this, open_exts](const std::string& arg) {
    if (!arg.empty()) return open_path(arg);
    dialog.open("Open", FileDialog::Mode::open, open_exts, dialog_dir(), [this](const fs::path& p) { open_path(p); });
  });
  add("file.save", "Save", "Ctrl+S", [this](const std::string&) { save_all(); },
      [this] { return s.face.has_image() || s.training_doc.loaded; });
  add("file.save-as", "Save annotation as...", "Ctrl+Shift+S", [this](const std::string& arg) {
    if (!arg.empty()) return save_face_as(arg);
    dialog.open("Save annotation as", FileDialog::Mode::save, {".json"}, dialog_dir(),
                [this](const fs::path& p) { save_face_as(p); },
                s.face.image_path.stem().string() + ".fcp.json");
  }, has_face);
  add("file.import-points", "Import points (.pts/.tem/.json)...", "", [this](const std::string& arg) {
    auto import = [this](const fs::path& p) {
      try {
        Shape pts = import_points(p, *s.schema);
        record("import " + p.filename().string());
        s.edit.points = std::move(pts);
        points_changed();
        s.messages.info("imported " + std::to_string(s.edit.points.size()) + " points from " + p.filename().string());
      } catch (const std::exception& e) {
        s.messages.error(e.what());
      }
    };
    if (!arg.empty()) return import(arg);
    dialog.open("Import points", FileDialog::Mode::open, {".pts", ".tem", ".json"}, dialog_dir(), import);
  }, has_face);
  auto export_points = [this](const std::string& ext) {
    return [this, ext](const std::string& arg) {
      auto write = [this](const fs::path& p) {
        try {
          if (!s.face_complete()) throw Error("export needs all " + std::to_string(s.schema->size()) + " points");
          write_point_file(p, s.edit.points);
          s.messages.info("exported " + p.string());
        } catch (const std::exception& e) {
          s.messages.error(e.what());
        }
      };
      if (!arg.empty()) return write(arg);
      dialog.open("Export points", FileDialog::Mode::save, {ext}, dialog_dir(), write,
                  s.face.image_path.stem().string() + ext);
    };
  };
  add("file.export-pts", "Export .pts...", "", export_points(".pts"), [this] { return s.face_complete(); });
  add("file.export-tem", "Export .tem...", "", export_points(".tem"), [this] { return s.face_complete(); });
  add("file.quit", "Quit", "Ctrl+Q", [this](const std::string&) { on_close_requested(); });
  add("file.quit-discard", "Quit without saving", "", [this](const std::string&) {
    remove_autosave();
    exit_now_ = true;
  });
  add("file.clear-recent", "Clear recent files", "", [this](const std::string&) { s.recent.clear(); });

  add("edit.undo", "Undo", "Ctrl+Z", [this](const std::string&) {
    const std::string label = s.undo.can_undo() ? s.undo.undo_label() : "";
    if (s.undo.undo(s.edit)) {
      s.annotate.replace = -1;
      s.messages.info("undid " + label);
    }
  }, [this] { return s.undo.can_undo(); });
  add("edit.redo", "Redo", "Ctrl+Shift+Z", [this](const std::string&) {
    const std::string label = s.undo.can_redo() ? s.undo.redo_label() : "";
    if (s.undo.redo(s.edit)) s.messages.info("redid " + label);
  }, [this] { return s.undo.can_redo(); });
  add("edit.remove-last-point", "Remove last point", "Backspace", [this](const std::string&) {
    record("remove point " + std::to_string(s.edit.points.size() - 1));
    s.edit.points.pop_back();
    s.annotate.selected = -1;
    points_changed();
  }, [this] { return !s.edit.points.empty(); });
  add("edit.replace-selected", "Re-place selected point", "R", [this](const std::string&) {
    s.annotate.replace = s.annotate.selected;
  }, [this] { return s.annotate.selected >= 0; });
  add("edit.clear-points", "Clear all points", "", [this](const std::string&) {
    record("clear points");
    s.edit.points.clear();
    s.annotate = {};
    points_changed();
  }, [this] { return !s.edit.points.empty(); });

  // The paper's future work: dlib places all 30 points; the user then corrects them.
  add("edit.auto-place", "Auto-place all points (dlib)", "Ctrl+D", [this](const std::string&) {
    try {
      const auto faces = detect::detect_faces(convert_channels(s.face.image, 3));
      if (faces.empty()) {
        s.messages.error("auto-place: no face found in " + s.face.image_path.filename().string());
        return;
      }
      record("auto-place points");
      s.edit.points = faces.front().fcp30;
      s.annotate.selected = -1;
      s.annotate.replace = -1;
      points_changed();
      s.messages.info("auto-placed 30 points (dlib, confidence " + std::to_string(faces.front().score) +
                      "): check them, drag any that are off");
    } catch (const std::exception& e) {
      s.messages.error(std::string("auto-place: ") + e.what());
    }
  }, [this] { return s.face.has_image() && detect::detection_available(); });

  add("view.annotate", "Annotate", "F1", [this](const std::string&) { set_view(View::annotate); });
  add("view.train", "Train", "F2", [this](const std::string&) { set_view(View::train); });
  add("view.mix", "Mix", "F3", [this](const std::string&) { set_view(View::mix); });
  add("view.teach", "Teach", "F4", [this](const std::string&) { set_view(View::teach); });
  add("view.fit", "Fit to window", "F", [this](const std::string&) {
    annotate_panel.image.view.fit_pending = true;
    mix_panel.neutral.view.fit_pending = true;
    mix_panel.synthesized.view.fit_pending = true;
    teach_panel.image.view.fit_pending = true;
  });
  add("view.toggle-neutral", "Toggle neutral / synthesized", "Tab", [this](const std::string&) {
    s.mix.layout = s.mix.layout == MixLayout::synthesized ? MixLayout::neutral : MixLayout::synthesized;
  });
  add("view.side-by-side", "Side by side", "", [this](const std::string&) { s.mix.layout = MixLayout::side_by_side; });
  add("view.points", "Show points", "", [this](const std::string&) { s.mix.show_points = !s.mix.show_points; });
  add("view.mesh", "Show mesh", "", [this](const std::string&) { s.mix.show_mesh = !s.mix.show_mesh; });
  add("view.arrows", "Show arrows", "", [this](const std::string&) { s.mix.show_arrows = !s.mix.show_arrows; });

  add("mix.reset", "Neutral (all sliders 0)", "0", [this](const std::string&) {
    record("reset sliders");
    s.edit.mix = {};
  });
  add("mix.set", "Set sliders (happy=1,sad=0.5)", "", [this](const std::string& arg) {
    EmotionVector e{};
    std::size_t start = 0;
    while (start < arg.size()) {
      auto end = arg.find(',', start);
      if (end == std::string::npos) end = arg.size();
      const std::string item = arg.substr(start, end - start);
      const auto eq = item.find('=');
      const int i = eq == std::string::npos ? -1 : emotion_index(item.substr(0, eq));
      if (i < 0) return s.messages.error("mix.set: expected name=value, got '" + item + "'");
      e[static_cast<std::size_t>(i)] = std::clamp(std::atof(item.c_str() + eq + 1), 0.0, 1.0);
      start = end + 1;
    }
    record("set sliders");
    s.edit.mix = e;
  });
  for (const Preset& p : figure2_presets()) {
    add("mix.preset." + p.id, p.label, "", [this, p](const std::string&) {
      record("preset " + p.label);
      s.edit.mix = p.emotion;
    });
  }
  add("mix.play", "Play neutral -> sliders", "P", [this](const std::string&) {
    s.mix.playing = true;
    s.mix.play_started = now;
    s.mix.play_t = 0.0;
  });
  add("mix.export-frame", "Export frame as PNG...", "Ctrl+E", [this](const std::string& arg) {
    if (!arg.empty()) return export_frame(arg);
    dialog.open("Export frame", FileDialog::Mode::save, {".png"}, dialog_dir(),
                [this](const fs::path& p) { export_frame(p); }, s.face.image_path.stem().string() + "_mix.png");
  }, [this] { return s.face_complete() && s.model.model != nullptr; });
  add("mix.export-animation", "Export animation (PNG sequence)...", "", [this](const std::string& arg) {
    if (!arg.empty()) return export_animation(arg);
    dialog.open("Export animation into folder", FileDialog::Mode::folder, {}, dialog_dir(),
                [this](const fs::path& p) { export_animation(p); });
  }, [this] { return s.face_complete() && s.model.model != nullptr; });

  add("train.new", "New training set", "", [this](const std::string&) {
    record("new training set");
    s.edit.training = TrainingSet{};
    s.edit.training.description = "new training set";
    s.training_doc = TrainingDocument{};
    s.training_doc.loaded = true;
    s.training_doc.saved_revision = -1;
    training_changed();
    s.view = View::train;
  });
  add("train.open", "Open training set...", "", [this](const std::string& arg) {
    if (!arg.empty()) return open_path(arg);
    dialog.open("Open training set", FileDialog::Mode::open, {".json"}, dialog_dir(), [this](const fs::path& p) { open_path(p); });
  });
  add("train.open-default", "Open bundled training set", "", [this](const std::string&) {
    open_path(asset_path("training/default.json"));
  });
  add("train.add-subject", "Add subject (neutral photo)...", "", [this](const std::string& arg) {
    if (!arg.empty()) return add_training_subject(arg);
    dialog.open("Add subject: neutral photo", FileDialog::Mode::open, {".png", ".jpg", ".jpeg"}, dialog_dir(),
                [this](const fs::path& p) { add_training_subject(p); });
  });
  add("train.add-expressive", "Add expressive photo to the last subject...", "", [this](const std::string& arg) {
    const int last = static_cast<int>(s.edit.training.subjects.size()) - 1;
    if (!arg.empty()) return add_expressive_photo(last, arg);
    dialog.open("Add expressive photo", FileDialog::Mode::open, {".png", ".jpg", ".jpeg"}, dialog_dir(),
                [this, last](const fs::path& p) { add_expressive_photo(last, p); });
  }, [this] { return !s.edit.training.subjects.empty(); });
  add("train.save-as", "Save training set as...", "", [this](const std::string& arg) {
    if (!arg.empty()) return save_training_as(arg);
    dialog.open("Save training set", FileDialog::Mode::save, {".json"}, dialog_dir(),
                [this](const fs::path& p) { save_training_as(p); }, "training.json");
  }, [this] { return s.training_doc.loaded; });
  add("train.run", "Train model", "", [this](const std::string& arg) { train_panel.train(*this, arg); },
      [this] { return s.training_doc.loaded; });
  add("model.load", "Load model...", "", [this](const std::string& arg) {
    if (!arg.empty()) return load_model_file(arg);
    dialog.open("Load model", FileDialog::Mode::open, {".json"}, dialog_dir(), [this](const fs::path& p) { load_model_file(p); });
  });
  add("model.save", "Save model...", "", [this](const std::string& arg) {
    auto write = [this](const fs::path& p) {
      try {
        save_model(p, *s.model.model);
        s.model.label = p.filename().string();
        s.messages.info("saved model " + p.string());
      } catch (const std::exception& e) {
        s.messages.error(e.what());
      }
    };
    if (!arg.empty()) return write(arg);
    dialog.open("Save model", FileDialog::Mode::save, {".json"}, dialog_dir(), write, s.model.model->kind() + ".json");
  }, [this] { return s.model.model != nullptr; });
  add("app.screenshot", "Screenshot of the window", "", [this](const std::string& arg) {
    screenshot_path_ = arg.empty() ? "mien-screenshot.png" : arg;
  });

  commands.bind({GLFW_KEY_O, true, false, "file.open"});
  commands.bind({GLFW_KEY_S, true, false, "file.save"});
  commands.bind({GLFW_KEY_S, true, true, "file.save-as"});
  commands.bind({GLFW_KEY_Q, true, false, "file.quit"});
  commands.bind({GLFW_KEY_Z, true, false, "edit.undo"});
  commands.bind({GLFW_KEY_Z, true, true, "edit.redo"});
  commands.bind({GLFW_KEY_Y, true, false, "edit.redo"});
  commands.bind({GLFW_KEY_E, true, false, "mix.export-frame"});
  commands.bind({GLFW_KEY_BACKSPACE, false, false, "edit.remove-last-point"});
  commands.bind({GLFW_KEY_R, false, false, "edit.replace-selected"});
  commands.bind({GLFW_KEY_F1, false, false, "view.annotate"});
  commands.bind({GLFW_KEY_F2, false, false, "view.train"});
  commands.bind({GLFW_KEY_F3, false, false, "view.mix"});
  commands.bind({GLFW_KEY_F4, false, false, "view.teach"});
  commands.bind({GLFW_KEY_F, false, false, "view.fit"});
  commands.bind({GLFW_KEY_TAB, false, false, "view.toggle-neutral"});
  commands.bind({GLFW_KEY_P, false, false, "mix.play"});
  commands.bind({GLFW_KEY_0, false, false, "mix.reset"});
}

void App::handle_key_bindings() {
  keys_.swap(key_queue_);
  key_queue_.clear();
  const ImGuiIO& io = ImGui::GetIO();
  if (dialog.is_open() || ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) return;
  std::vector<KeyEvent> rest;
  for (const KeyEvent& k : keys_) {
    const bool ctrl = (k.mods & GLFW_MOD_CONTROL) != 0;
    const bool shift = (k.mods & GLFW_MOD_SHIFT) != 0;
    bool used = false;
    for (const KeyBinding& b : commands.bindings()) {
      if (b.key != k.key || b.ctrl != ctrl || b.shift != shift) continue;
      if (!b.ctrl && io.WantTextInput) continue;
      commands.run(b.command);
      used = true;
      break;
    }
    if (!used) rest.push_back(k);
  }
  keys_.swap(rest);
}

// ---------------------------------------------------------------- frame

void App::on_close_requested() {
  if (s.dirty()) ask_unsaved_ = true;
  else exit_now_ = true;
}

bool App::busy() const {
  return s.mix.playing || !script_.empty() || frame_index_ < 5 || ImGui::IsAnyMouseDown() ||
         !screenshot_path_.empty();
}

void App::run_pending_script() {
  if (frame_index_ < 3) return;  // let the first layouts settle
  if (script_wait_frames_ > 0) {
    --script_wait_frames_;
    return;
  }
  while (!script_.empty()) {
    auto [name, arg] = script_.front();
    script_.pop_front();
    if (name == "wait") {
      script_wait_frames_ = arg.empty() ? 1 : std::max(1, std::atoi(arg.c_str()));
      return;
    }
    if (!commands.run(name, arg)) s.messages.error("--exec: unknown or disabled command '" + name + "'");
    if (name == "app.screenshot") return;  // one screenshot per frame
  }
}

void App::autosave_if_due() {
  if (!s.options.autosave || !s.face_dirty() || is_bundled(s.face.annotation_path)) return;
  if (now - s.last_autosave < 5.0 || s.edit.points == s.last_autosaved_points) return;
  s.last_autosave = now;
  try {
    save_face_annotation(autosave_path_for(s.face.annotation_path), s.face.image_path, s.edit.points);
    s.last_autosaved_points = s.edit.points;
  } catch (const std::exception& e) {
    s.messages.info(std::string("autosave failed: ") + e.what());
  }
}

void App::update_stats() {
  s.stats.last_frame_ms = (now - last_frame_time_) * 1000.0;
  last_frame_time_ = now;
}

void App::note_frame_cost(double ms) {
  FrameStats& st = s.stats;
  st.cost_ms = ms;
  // Only frames that redrew the warp count: idle frames (waiting for events) would
  // make the average meaningless.
  if (live.warped_this_frame()) {
    ++st.frames_in_window;
    st.window_sum += st.last_frame_ms;
    st.window_max = std::max(st.window_max, st.last_frame_ms);
    st.cost_sum += ms;
    st.cost_max = std::max(st.cost_max, ms);
    st.warp_sum += live.warp_ms();
    ++st.warp_count;
  }
  if (now - st.window_start < 1.0) return;
  if (st.frames_in_window > 0) {
    st.avg_ms = st.window_sum / st.frames_in_window;
    st.max_ms = st.window_max;
    st.warp_ms = st.warp_sum / std::max(1, st.warp_count);
    st.avg_cost_ms = st.cost_sum / st.frames_in_window;
    st.max_cost_ms = st.cost_max;
    if (s.options.stats) {
      std::printf("stats: %d warped frames; frame cost avg %.2f ms max %.2f ms; interval avg %.2f ms max %.2f ms; "
                  "model+warp avg %.2f ms (image %dx%d)\n",
                  st.frames_in_window, st.avg_cost_ms, st.max_cost_ms, st.avg_ms, st.max_ms, st.warp_ms,
                  s.face.image.width, s.face.image.height);
      std::fflush(stdout);
    }
  }
  st.frames_in_window = 0;
  st.window_sum = st.window_max = st.warp_sum = st.cost_sum = st.cost_max = 0.0;
  st.warp_count = 0;
  st.window_start = now;
}

void App::frame() {
  now = glfwGetTime();
  run_pending_script();
  handle_key_bindings();
  frame_start_edit_ = s.edit;
  if (s.mix.playing) {
    s.mix.play_t = std::min(1.0, (now - s.mix.play_started) / std::max(0.1, s.mix.play_seconds));
    if (s.mix.play_t >= 1.0) s.mix.playing = false;
  }

  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(io.DisplaySize);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.0f);
  ImGui::Begin("mien", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_MenuBar | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoSavedSettings);
  ImGui::PopStyleVar();
  draw_menu_bar();
  draw_toolbar();

  const float status_h = ImGui::GetFrameHeightWithSpacing();
  const float side_w = 350.0f;
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  ImGui::BeginChild("side", ImVec2(side_w, avail.y - status_h), true);
  switch (s.view) {
    case View::annotate: annotate_panel.draw_side(*this); break;
    case View::train: train_panel.draw_side(*this); break;
    case View::mix: mix_panel.draw_side(*this); break;
    case View::teach: teach_panel.draw_side(*this); break;
  }
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("main", ImVec2(0, avail.y - status_h), false,
                    ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  const ImVec2 main_size = ImGui::GetContentRegionAvail();
  switch (s.view) {
    case View::annotate: annotate_panel.draw_main(*this, main_size); break;
    case View::train: train_panel.draw_main(*this, main_size); break;
    case View::mix: mix_panel.draw_main(*this, main_size); break;
    case View::teach: teach_panel.draw_main(*this, main_size); break;
  }
  ImGui::EndChild();
  draw_status_bar();
  draw_modals();
  dialog.draw();
  ImGui::End();

  autosave_if_due();
  update_stats();
  layout.text("view", view_name(s.view));
  layout.text("title", title());
  layout.text("status", s.messages.status);
  layout.value("placed", static_cast<double>(s.edit.points.size()));
  layout.value("frame", frame_index_);
  for (std::size_t i = 0; i < kEmotionCount; ++i) layout.value("mix." + std::string(kEmotionNames[i]), s.edit.mix[i]);
  layout.end_frame(static_cast<int>(io.DisplaySize.x), static_cast<int>(io.DisplaySize.y));
  ++frame_index_;
  if (s.quit_requested) {
    s.quit_requested = false;
    on_close_requested();
  }
}

void App::after_render(int fb_w, int fb_h) {
  if (screenshot_path_.empty()) return;
  Image shot(fb_w, fb_h, 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, fb_w, fb_h, GL_RGBA, GL_UNSIGNED_BYTE, shot.pixels.data());
  Image flipped(fb_w, fb_h, 4);  // GL rows are bottom-up
  for (int y = 0; y < fb_h; ++y) std::copy_n(shot.row(fb_h - 1 - y), shot.stride(), flipped.row(y));
  try {
    save_png(screenshot_path_, flipped);
    s.messages.info("screenshot " + screenshot_path_);
  } catch (const std::exception& e) {
    s.messages.error(e.what());
  }
  screenshot_path_.clear();
}

void App::draw_menu_bar() {
  if (!ImGui::BeginMenuBar()) return;
  auto item = [this](const char* name) {
    const Command* c = commands.find(name);
    if (!c) return;
    if (ImGui::MenuItem(c->label.c_str(), c->shortcut.empty() ? nullptr : c->shortcut.c_str(), false,
                        commands.is_enabled(name)))
      commands.run(name);
  };
  if (ImGui::BeginMenu("File")) {
    item("file.open");
    if (ImGui::BeginMenu("Open recent", !s.recent.entries().empty())) {
      for (const std::string& r : s.recent.entries())
        if (ImGui::MenuItem(r.c_str())) {
          std::string path = r;  // open_path may reorder the list we iterate
          ImGui::EndMenu();
          ImGui::EndMenu();
          ImGui::EndMenuBar();
          open_path(path);
          return;
        }
      ImGui::Separator();
      item("file.clear-recent");
      ImGui::EndMenu();
    }
    item("file.save");
    item("file.save-as");
    ImGui::Separator();
    item("file.import-points");
    item("file.export-pts");
    item("file.export-tem");
    ImGui::Separator();
    item("train.new");
    item("train.open");
    item("train.open-default");
    item("train.save-as");
    item("model.load");
    item("model.save");
    ImGui::Separator();
    item("mix.export-frame");
    item("mix.export-animation");
    ImGui::Separator();
    item("file.quit");
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    const std::string undo = s.undo.can_undo() ? "Undo " + s.undo.undo_label() : "Undo";
    const std::string redo = s.undo.can_redo() ? "Redo " + s.undo.redo_label() : "Redo";
    if (ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, s.undo.can_undo())) commands.run("edit.undo");
    if (ImGui::MenuItem(redo.c_str(), "Ctrl+Shift+Z / Ctrl+Y", false, s.undo.can_redo())) commands.run("edit.redo");
    ImGui::Separator();
    item("edit.remove-last-point");
    item("edit.replace-selected");
    item("edit.clear-points");
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    item("view.annotate");
    item("view.train");
    item("view.mix");
    item("view.teach");
    ImGui::Separator();
    item("view.fit");
    item("view.side-by-side");
    item("view.toggle-neutral");
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Presets")) {
    item("mix.reset");
    for (const Preset& p : figure2_presets()) {
      if (p.id == "happy-1.0" || p.id == "happy+sad") ImGui::Separator();
      item(("mix.preset." + p.id).c_str());
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    ImGui::TextUnformatted("Commands (for --exec and key bindings):");
    for (const auto& [name, c] : commands.all())
      ImGui::Text("%-28s %-10s %s", name.c_str(), c.shortcut.c_str(), c.label.c_str());
    ImGui::EndMenu();
  }
  ImGui::EndMenuBar();
}

void App::draw_toolbar() {
  const std::pair<View, const char*> views[] = {
      {View::annotate, "Annotate (F1)"}, {View::train, "Train (F2)"}, {View::mix, "Mix (F3)"}, {View::teach, "Teach (F4)"}};
  for (const auto& [v, label] : views) {
    const bool active = s.view == v;
    if (active) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::Button(label)) set_view(v);
    layout.item(std::string("tab.") + view_name(v));
    if (active) ImGui::PopStyleColor();
    ImGui::SameLine();
  }
  ImGui::TextDisabled("|  %s", title().c_str());
}

void App::draw_status_bar() {
  ImGui::Separator();
  const FrameStats& st = s.stats;
  ImGui::Text("%s", s.messages.status.c_str());
  char right[160];
  std::snprintf(right, sizeof right, "points %zu/%zu  |  frame %.1f ms (while warping: avg %.1f, max %.1f)  model+warp %.1f ms",
                s.edit.points.size(), s.schema->size(), st.cost_ms, st.avg_cost_ms, st.max_cost_ms, live.warp_ms());
  ImGui::SameLine(std::max(ImGui::GetWindowWidth() - ImGui::CalcTextSize(right).x - 16.0f, 300.0f));
  ImGui::TextDisabled("%s", right);
}

void App::draw_modals() {
  if (!s.messages.pending_error.empty() && !ImGui::IsPopupOpen("Problem")) ImGui::OpenPopup("Problem");
  if (ImGui::BeginPopupModal("Problem", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::PushTextWrapPos(560.0f);
    ImGui::TextUnformatted(s.messages.pending_error.c_str());
    ImGui::PopTextWrapPos();
    if (ImGui::Button("OK", ImVec2(120, 0)) || ImGui::IsKeyPressed(GLFW_KEY_ENTER) || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) {
      s.messages.pending_error.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }

  if (!s.autosave_offer.empty() && !ImGui::IsPopupOpen("Restore autosave?")) ImGui::OpenPopup("Restore autosave?");
  if (ImGui::BeginPopupModal("Restore autosave?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("An autosave newer than the saved annotation exists:\n%s", s.autosave_offer.c_str());
    if (ImGui::Button("Restore")) {
      try {
        Shape pts = import_points(s.autosave_offer, *s.schema);
        record("restore autosave");
        s.edit.points = std::move(pts);
        points_changed();
        s.messages.info("restored the autosave (not yet saved)");
      } catch (const std::exception& e) {
        s.messages.error(e.what());
      }
      s.autosave_offer.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard it")) {
      std::error_code ec;
      fs::remove(s.autosave_offer, ec);
      s.autosave_offer.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Not now")) {
      s.autosave_offer.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }

  if (ask_unsaved_) {
    ImGui::OpenPopup("Unsaved changes");
    ask_unsaved_ = false;
    closing_ = true;
  }
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("There are unsaved changes:");
    if (s.face_dirty()) ImGui::BulletText("annotation of %s", s.face.image_path.filename().string().c_str());
    if (s.training_dirty()) ImGui::BulletText("the training set");
    if (ImGui::Button("Save and quit")) {
      ImGui::CloseCurrentPopup();
      if (save_all()) exit_now_ = true;
      closing_ = false;
    }
    ImGui::SameLine();
    if (ImGui::Button("Quit without saving")) {
      remove_autosave();
      exit_now_ = true;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) {
      closing_ = false;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

}  // namespace mien::gui
