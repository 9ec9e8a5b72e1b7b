// App: opening and saving files (photos, annotations, training sets, models), recent
// files, autosave, and the training set's photos. Problems become messages, never throws.
#include <system_error>

#include "gui/app.h"
#include "gui/photo_preview.h"
#include "mien/error.h"
#include "mien/paths.h"
#include "mien/point_checks.h"

namespace mien::gui {
namespace fs = std::filesystem;
namespace {

/// A photo's revision: never reused, even by another App in the same process, so the
/// renderer re-uploads whenever the photo it shows is another one.
int next_image_revision() {
  static int revisions = 0;
  return ++revisions;
}

}  // namespace

fs::path App::dialog_dir() const {
  if (state.face.has_image() && !is_bundled(state.face.image_path)) return state.face.image_path.parent_path();
  std::error_code ec;
  return fs::current_path(ec);
}

void App::open_face(LoadedFace loaded) {
  state.face = std::move(loaded.doc);
  state.subject_neutral = FaceDocument{};  // open_training_photo sets it again for an expressive photo
  state.face.image_revision = next_image_revision();
  state.edit.points = loaded.points;
  state.annotate = {};
  fit_views();
  state.last_autosaved_points = state.edit.points;
  state.journal.close();  // the previous face's journal; this face's starts with its first edit
  state.autosave_offer.clear();
  if (!loaded.autosave.empty() && state.options.autosave_prompt) state.autosave_offer = loaded.autosave.string();
  state.view = state.face_complete() ? (state.view == View::annotate || state.view == View::train ? View::mix : state.view)
                             : View::annotate;
  // No point count here: the status bar counts the points as they change.
  state.messages.info("opened " + state.face.image_path.filename().string());
}

void App::photo_arrived(Image image, Image display, int display_factor) {
  FaceDocument& f = state.face;
  f.image = std::move(image);
  f.display = std::move(display);
  f.display_factor = f.display.empty() ? 1 : display_factor;
  f.loading_width = f.loading_height = 0;
  f.image_revision = next_image_revision();  // the renderer uploads the display copy in place of the preview
  state.messages.info("loaded " + f.image_path.filename().string() + " (" + std::to_string(f.image.width) + "x" +
                      std::to_string(f.image.height) + ")");
}

void App::close_loading_face() {
  if (!state.face.loading()) return;
  // Points placed on the preview are in the face's edit journal: opening the photo
  // again offers them.
  state.face = FaceDocument{};
  state.edit.points.clear();
  state.annotate = {};
  state.journal.close();
  state.last_autosaved_points.clear();
  state.undo.clear();
}

void App::settle_journal() {
  PhaseTimer timer(phases.journal_ms);
  state.journal.drain();
}

void App::open_path(const fs::path& path) {
  settle_journal();
  try {
    switch (classify_file(path)) {
      case FileKind::photo: {
        if (is_large_photo_file(path)) {  // decoded on a worker; the window keeps drawing (app_jobs.cpp)
          open_photo_in_background(path);
          break;
        }
        LoadedFace loaded = load_face_from_photo(path, *state.schema);
        open_face(std::move(loaded));
        break;
      }
      case FileKind::annotation: {
        LoadedFace loaded = load_face_from_annotation(path, *state.schema);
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
        LoadedFace loaded = load_face_from_photo(photo, *state.schema);
        loaded.points = import_points(path, *state.schema);
        check_points_fit(loaded.points, loaded.doc.image, path.string());
        open_face(std::move(loaded));
        break;
      }
      case FileKind::training_set: {
        TrainingSet set = read_training_set(path, *state.schema);
        state.edit.training = std::move(set);
        state.training_doc.loaded = true;
        std::error_code ec;
        state.training_doc.path = fs::absolute(path, ec);
        state.training_doc.saved_revision = ++state.edit.training_revision;
        state.view = View::train;
        state.messages.info("opened training set " + path.filename().string());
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
      if (std::string problem = state.recent.add(path); !problem.empty()) state.messages.info(problem);
    }
  } catch (const std::exception& e) {
    state.messages.error(e.what());
  }
}

void App::load_model_file(const fs::path& path) {
  try {
    state.model.model = load_model(path);
    state.model.label = path.filename().string();
    state.model.report.reset();
    state.model.notes.clear();
    state.model.unsaved = false;
    ++state.model.revision;
    state.messages.info("model " + path.filename().string() + " (" + state.model.model->kind() + ") loaded");
    if (!is_bundled(path)) state.recent.add(path);
  } catch (const std::exception& e) {
    state.messages.error(e.what());
  }
}

void App::remove_autosave() {
  if (!state.face.has_image()) return;
  // Both removed by the journal's thread, after what it was asked to write before.
  state.journal.remove(autosave_path_for(state.face.annotation_path));  // an older app's autosave
  state.journal.remove(journal_path_for(state.face.annotation_path));
  state.last_autosaved_points = state.edit.points;
}

void App::compact_journal(const fs::path& saved_to) {
  // After a save the annotation holds every edit: the journal starts again from it
  // (compaction: one base record), ready for the next edit. Saved elsewhere (Save As),
  // the old journal is removed and the new place gets one with its first edit. The
  // journal's thread does it (a failed compaction removes the journal there).
  state.journal.remove(autosave_path_for(state.face.annotation_path));
  if (state.journal.is_open() && state.journal.path() == journal_path_for(saved_to)) {
    state.journal.compact(state.edit.points);
    state.last_autosaved_points = state.edit.points;
    return;
  }
  remove_autosave();
}

void App::save_face_as(const fs::path& path) {
  try {
    fs::path target = path;
    if (target.extension() != ".json") target += ".json";
    save_face_annotation(target, state.face.image_path, state.edit.points);
    compact_journal(fs::absolute(target));
    state.face.annotation_path = fs::absolute(target);
    state.face.saved_points = state.edit.points;
    state.recent.add(target);
    state.messages.info("saved " + target.string());
  } catch (const std::exception& e) {
    state.messages.error(e.what());
  }
}

void App::save_training_as(const fs::path& path) {
  try {
    write_training_set(path, state.edit.training, true);
    state.training_doc.path = fs::absolute(path);
    state.training_doc.saved_revision = state.edit.training_revision;
    state.recent.add(path);
    state.messages.info("saved training set " + path.string());
  } catch (const std::exception& e) {
    state.messages.error(e.what());
  }
}

bool App::save_face() {
  if (!state.face.has_image()) return true;
  if (is_bundled(state.face.annotation_path) || state.face.annotation_path.empty()) {
    if (!state.face_dirty()) return true;
    commands.run("file.save-as");
    return false;
  }
  try {
    save_face_annotation(state.face.annotation_path, state.face.image_path, state.edit.points);
    compact_journal(state.face.annotation_path);
    state.face.saved_points = state.edit.points;
    state.messages.info("saved " + state.face.annotation_path.string());
    keep_queue_states();
    return true;
  } catch (const std::exception& e) {
    state.messages.error(e.what());
    return false;
  }
}

bool App::save_training() {
  if (!state.training_doc.loaded) return true;
  if (state.training_doc.path.empty() || is_bundled(state.training_doc.path)) {
    dialog.open("Save training set", FileDialog::Mode::save, {".json"}, dialog_dir(),
                [this](const fs::path& p) { save_training_as(p); }, "training.json");
    return false;
  }
  save_training_as(state.training_doc.path);
  return !state.training_dirty();
}

void App::save_model_as(const fs::path& path) {
  try {
    if (!state.model.model) throw Error("no model to save");
    save_model(path, *state.model.model);
    state.model.label = path.filename().string();
    state.model.unsaved = false;
    state.messages.info("saved model " + path.string());
  } catch (const std::exception& e) {
    state.messages.error(e.what());
  }
}

void App::save_current_view() {
  switch (state.view) {
    case View::train:
      if (!state.training_doc.loaded) state.messages.info("nothing to save: no training set is open");
      else save_training();
      break;
    case View::annotate:
    case View::mix:
    case View::teach:
      // Annotate edits the open face's points; Mix and Teach show them (and the
      // sliders, which are not a file). The training set and the model have their own
      // saves (Train view, Model menu).
      if (!state.face.has_image()) state.messages.info("nothing to save: no photo is open");
      else if (state.view != View::annotate && !state.face_dirty())
        state.messages.info("nothing to save here (the annotation is saved; Model > Save model saves a model)");
      else save_face();
      break;
  }
}

void App::save_all_and_quit() {
  saving_to_quit_ = true;
  quit_step_ = QuitSave::none;
  continue_saving_to_quit();
}

void App::continue_saving_to_quit() {
  if (!saving_to_quit_) return;
  while (!dialog.is_open()) {  // a file dialog asks for a path: the next step waits for it
    if (quit_step_ != QuitSave::none) {
      const bool still = quit_step_ == QuitSave::face ? state.face_dirty()
                         : quit_step_ == QuitSave::training ? state.training_dirty() : state.model.unsaved;
      if (still) {  // its dialog was cancelled, or the save failed (its error is shown)
        const char* what = quit_step_ == QuitSave::face ? "the annotation" : quit_step_ == QuitSave::training ? "the training set" : "the model";
        saving_to_quit_ = false;
        quit_step_ = QuitSave::none;
        state.messages.info(std::string("not quitting: ") + what + " is not saved");
        return;
      }
    }
    if (state.face_dirty()) {
      quit_step_ = QuitSave::face;
      save_face();  // Save As (a dialog) for the bundled face
    } else if (state.training_dirty()) {
      quit_step_ = QuitSave::training;
      save_training();  // a dialog when it was never saved
    } else if (state.model.unsaved) {
      quit_step_ = QuitSave::model;
      dialog.open("Save model", FileDialog::Mode::save, {".json"}, dialog_dir(),
                  [this](const fs::path& p) { save_model_as(p); }, state.model.model->kind() + ".json");
    } else {
      saving_to_quit_ = false;
      quit_step_ = QuitSave::none;
      commands.run("file.quit-discard");
      return;
    }
  }
}

bool App::save_all() {
  bool all_saved = true;
  if (state.face_dirty()) all_saved = save_face() && all_saved;
  if (state.training_dirty()) all_saved = save_training() && all_saved;
  // One file dialog at a time: the model asks for its path when nothing else did.
  if (state.model.unsaved && all_saved) {
    dialog.open("Save model", FileDialog::Mode::save, {".json"}, dialog_dir(),
                [this](const fs::path& p) { save_model_as(p); }, state.model.model->kind() + ".json");
    all_saved = false;
  }
  return all_saved && !state.dirty();
}

namespace {

/// Where a training photo and its annotation are: paths in the set are relative to
/// the set's file (or the working folder before it is saved), a photo relative to its
/// annotation.
struct TrainingPhotoPaths {
  fs::path image, annotation;
};

TrainingPhotoPaths training_photo_paths(const TrainingDocument& doc, const Subject& subject, int entry) {
  const fs::path base = doc.path.empty() ? fs::current_path() : doc.path.parent_path();
  const Annotation& a = entry < 0 ? subject.neutral : subject.expressive[static_cast<std::size_t>(entry)].annotation;
  const fs::path rel = entry < 0 ? subject.neutral_path : subject.expressive[static_cast<std::size_t>(entry)].annotation_path;
  const fs::path annotation = rel.empty() ? fs::path() : (rel.is_absolute() ? rel : base / rel);
  fs::path image = a.image;
  if (!image.empty() && !image.is_absolute()) image = (annotation.empty() ? base : annotation.parent_path()) / image;
  if (image.empty()) throw FileError(annotation.string(), "names no photo");
  image = image.lexically_normal();
  return {image, annotation.empty() ? annotation_path_for(image) : annotation};
}

}  // namespace

void App::open_training_photo(int subject_index, int entry) {
  auto& subjects = state.edit.training.subjects;
  if (subject_index < 0 || subject_index >= static_cast<int>(subjects.size())) return;
  const Subject& subject = subjects[static_cast<std::size_t>(subject_index)];
  if (entry >= static_cast<int>(subject.expressive.size())) return;
  const Annotation& a = entry < 0 ? subject.neutral : subject.expressive[static_cast<std::size_t>(entry)].annotation;
  try {
    const TrainingPhotoPaths paths = training_photo_paths(state.training_doc, subject, entry);
    // An expressive photo: Mix and Teach keep warping the subject's neutral (loaded
    // first, so a missing neutral photo is reported before anything changes).
    FaceDocument neutral;
    if (entry >= 0) {
      const TrainingPhotoPaths n = training_photo_paths(state.training_doc, subject, -1);
      neutral.image_path = n.image;
      neutral.annotation_path = n.annotation;
      neutral.image = load_image(n.image);
      neutral.image_revision = next_image_revision();
      neutral.training_subject = subject_index;
    }
    LoadedFace loaded;
    loaded.doc.image_path = paths.image;
    loaded.doc.image = load_image(loaded.doc.image_path);
    loaded.doc.annotation_path = paths.annotation;
    loaded.points = a.points;
    std::error_code ec;
    loaded.doc.saved_points = fs::exists(loaded.doc.annotation_path, ec) ? a.points : Shape{};
    loaded.doc.training_subject = subject_index;
    loaded.doc.training_entry = entry;
    open_face(std::move(loaded));
    state.subject_neutral = std::move(neutral);
    state.view = View::annotate;
  } catch (const std::exception& e) {
    state.messages.error(e.what());
  }
}

void App::add_training_subject(const fs::path& photo) {
  settle_journal();
  try {
    LoadedFace face = load_face_from_photo(photo, *state.schema);  // validates the photo
    Subject subject;
    subject.id = photo.stem().string();
    subject.neutral_path = face.doc.annotation_path;
    subject.neutral.points = face.points;
    subject.neutral.image = photo.filename();
    record("add subject " + subject.id);
    if (!state.training_doc.loaded) {
      state.training_doc = TrainingDocument{};
      state.training_doc.loaded = true;
      state.training_doc.saved_revision = -1;
    }
    state.edit.training.subjects.push_back(std::move(subject));
    training_changed();
  } catch (const std::exception& e) {
    state.messages.error(e.what());
  }
}

void App::add_expressive_photo(int subject, const fs::path& photo) {
  settle_journal();
  try {
    if (subject < 0 || subject >= static_cast<int>(state.edit.training.subjects.size()))
      throw Error("add an expressive photo: there is no subject " + std::to_string(subject));
    LoadedFace face = load_face_from_photo(photo, *state.schema);
    ExpressiveEntry entry;
    entry.annotation_path = face.doc.annotation_path;
    entry.annotation.points = face.points;
    entry.annotation.image = photo.filename();
    record("add expressive photo " + photo.filename().string());
    state.edit.training.subjects[static_cast<std::size_t>(subject)].expressive.push_back(std::move(entry));
    training_changed();
  } catch (const std::exception& e) {
    state.messages.error(e.what());
  }
}


void App::import_points_file(const fs::path& p) {
  try {
    Shape pts = import_points(p, *state.schema);
    check_points_fit(pts, state.face.width(), state.face.height(), p.string());
    record("import " + p.filename().string());
    state.edit.points = std::move(pts);
    points_changed();
    state.messages.info("imported " + std::to_string(state.edit.points.size()) + " points from " + p.filename().string());
  } catch (const std::exception& e) {
    state.messages.error(e.what());
  }
}

void App::export_points(const fs::path& p) {
  try {
    if (!state.face_complete()) throw Error("export needs all " + std::to_string(state.schema->size()) + " points");
    write_point_file(p, state.edit.points);
    state.messages.info("exported " + p.string());
  } catch (const std::exception& e) {
    state.messages.error(e.what());
  }
}

void App::restore_autosave() {
  try {
    const fs::path offer = state.autosave_offer;
    Shape pts;
    if (offer.extension() == ".journal") {
      // Replay, then go on appending to the same journal after its last good record.
      settle_journal();
      const auto replay = replay_journal(offer);
      if (!replay) throw FileError(offer.string(), "the edit journal has gone");
      if (replay->points.size() > state.schema->size())
        throw FileError(offer.string(), "holds " + std::to_string(replay->points.size()) + " points; the " +
                                            state.schema->name() + " schema has " + std::to_string(state.schema->size()));
      check_points_fit(replay->points, state.face.width(), state.face.height(), offer.string());
      pts = replay->points;
      state.journal.resume(offer, *replay);
      state.last_autosaved_points = pts;
      if (replay->torn_tail) state.messages.info("the edit journal's last record was cut short (ignored)");
    } else {
      pts = import_points(offer, *state.schema);
    }
    record("restore unsaved edits");
    state.edit.points = std::move(pts);
    points_changed();
    state.messages.info("restored the unsaved edits (not yet saved)");
  } catch (const std::exception& e) {
    state.messages.error(e.what());
  }
  state.autosave_offer.clear();
}

void App::discard_autosave() {
  state.journal.close();
  state.journal.remove(state.autosave_offer);
  state.autosave_offer.clear();
  state.last_autosaved_points = state.edit.points;
}

}  // namespace mien::gui
