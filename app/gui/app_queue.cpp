// App: the face queue (queue_model.h). Moving to another face saves the one left when it
// has unsaved points (atomically, where its single-face save would write it: beside the
// photo, or in the state folder for a read-only folder). Batch Auto-place and batch
// export run as background jobs; the worker only reads photos and writes files, every
// change to the app's state is posted back to the UI thread.
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <system_error>

#include "detect/face_placement.h"
#include "detect/landmark_detector.h"
#include "gui/app.h"
#include "gui/photo_preview.h"
#include "gui/queue_export.h"
#include "mien/annotation.h"
#include "mien/error.h"
#include "mien/image.h"

namespace mien::gui {
namespace fs = std::filesystem;

void App::open_queue(FaceQueue queue, const std::string& what) {
  if (queue.empty()) return;
  if (state.queue.current() >= 0 && state.face_dirty() && !state.queue.empty()) {
    if (!queue_go(static_cast<std::size_t>(state.queue.current()))) return;  // saves the face left
  }
  state.queue = std::move(queue);
  state.previous_face_points.clear();
  // Auto-placed and reviewed are not in the points: they come back from the state file.
  const std::size_t restored = queue_states_.restore(state.queue);
  const std::size_t outputs = state.queue.left_out_outputs();
  state.messages.info("queue: " + what + ", " + state.queue.counter_text() +
                      (restored ? " (" + std::to_string(restored) + " auto-placed or reviewed, as left)" : "") +
                      (outputs ? "; left out " + std::to_string(outputs) + (outputs == 1 ? " image" : " images") +
                                     " mien made (exports)"
                               : ""));
  queue_go(0);
}

bool App::queue_go(std::size_t index) {
  FaceQueue& q = state.queue;
  if (index >= q.size()) return false;
  const int current = q.current();
  if (current >= 0 && static_cast<std::size_t>(current) < q.size() && state.face.has_image() &&
      state.face.image_path == q.item(static_cast<std::size_t>(current)).photo) {
    if (state.face_dirty()) {
      try {
        save_face_annotation(state.face.annotation_path, state.face.image_path, state.edit.points);
        remove_autosave();
        state.face.saved_points = state.edit.points;
      } catch (const std::exception& e) {
        state.messages.error(std::string("not moving on: ") + e.what());
        return false;
      }
    }
    q.mark_seen(static_cast<std::size_t>(current));
    if (state.face_complete()) state.previous_face_points = state.edit.points;
    keep_queue_states();
  }
  const QueueItem& item = q.item(index);
  if (!is_large_photo_file(item.photo)) settle_journal();  // (a large one's worker waits for it)
  const auto arrived = [this, index] {
    FaceQueue& queue = state.queue;
    state.undo.clear();  // undo never reaches into another face
    state.view = View::annotate;
    state.messages.info(queue.item(index).photo.filename().string() + "  (" + std::to_string(index + 1) + " of " +
                        std::to_string(queue.size()) + ", " + face_state_name(queue.item(index).state) + ";  " +
                        queue.counter_text() + ")");
    start_new_face();
  };
  if (is_large_photo_file(item.photo)) {
    q.set_current(static_cast<int>(index));
    open_photo_in_background(item.photo, arrived);
    return true;
  }
  try {
    LoadedFace loaded = load_face_from_photo(item.photo, *state.schema);
    q.set_current(static_cast<int>(index));
    open_face(std::move(loaded));
  } catch (const std::exception& e) {
    q.set_current(static_cast<int>(index));  // the strip shows where we are even when the photo is broken
    state.messages.error(e.what());
    return true;
  }
  arrived();
  return true;
}

void App::queue_step(int delta) {
  FaceQueue& q = state.queue;
  if (q.empty()) return;
  const std::optional<std::size_t> to = delta > 0 ? q.next() : q.previous();
  if (to) {
    queue_go(*to);
    return;
  }
  // At an end: the face is still saved and counted, so the last one is done too.
  const int current = q.current();
  if (current >= 0) queue_go(static_cast<std::size_t>(current));
  state.messages.info(std::string(delta > 0 ? "last" : "first") + " face of the queue;  " + q.counter_text());
}

void App::start_new_face() {
  if (!state.face.has_image() || !state.edit.points.empty()) return;
  if (state.queue_start == QueueStart::previous_face && state.previous_face_points.size() == state.schema->size()) {
    Shape pts = state.previous_face_points;
    for (Vec2& p : pts) p = glm::clamp(p, Vec2(0, 0), Vec2(state.face.width(), state.face.height()));
    record("start from the previous face's points");
    state.edit.points = std::move(pts);
    points_changed();
  } else if (state.queue_start == QueueStart::auto_place && detect::detection_available()) {
    // On a large photo's preview the load is still the running job: Auto-place (on the
    // display copy) starts when the photo has arrived (poll_jobs).
    if (state.face.loading()) auto_place_when_loaded = true;
    else auto_place_in_background();
  }
}

void App::queue_points_changed() {
  FaceQueue& q = state.queue;
  const int current = q.current();
  if (current < 0 || static_cast<std::size_t>(current) >= q.size()) return;
  if (q.item(static_cast<std::size_t>(current)).photo != state.face.image_path) return;
  q.update_points(static_cast<std::size_t>(current), state.edit.points.size(), state.schema->size());
}

void App::queue_auto_placed(std::size_t index, const fs::path& photo, const Shape& points) {
  FaceQueue& q = state.queue;
  if (index >= q.size() || q.item(index).photo != photo) return;  // the queue changed meanwhile
  const bool is_open = q.current() == static_cast<int>(index) && state.face.image_path == photo;
  if (is_open && state.edit.points.empty()) {
    record("auto-place (queue)");
    state.edit.points = points;
    state.face.saved_points = points;  // the worker wrote them
    state.last_autosaved_points = points;
    points_changed();
  }
  if (!is_open || state.edit.points == points) q.mark_auto_placed(index, points.size());
  keep_queue_states();  // the worker has written the annotation: its state goes with it
}

void App::keep_queue_states() {
  if (state.queue.empty()) return;
  if (const std::string problem = queue_states_.save(state.queue); !problem.empty())
    state.messages.info("queue states not kept: " + problem);
}

void App::queue_auto_place_all() {
  struct Todo {
    std::size_t index;
    fs::path photo, annotation;
  };
  std::vector<Todo> todo;
  const FaceQueue& q = state.queue;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const QueueItem& it = q.item(i);
    const bool open_with_points = q.current() == static_cast<int>(i) && !state.edit.points.empty();
    if (it.points == 0 && !open_with_points) todo.push_back({i, it.photo, it.annotation});
  }
  if (todo.empty()) {
    state.messages.info("auto-place: every face of the queue has points already");
    return;
  }
  const std::size_t n = todo.size();
  const bool started = job.start("Auto-place " + std::to_string(n) + " faces", [this, todo, n](JobControl& c) -> JobApply {
    auto errors = std::make_shared<std::vector<std::string>>();
    std::size_t placed = 0;
    for (std::size_t k = 0; k < n && !c.cancelled(); ++k) {
      const Todo& t = todo[k];
      c.progress(static_cast<double>(k) / static_cast<double>(n),
                 "face " + std::to_string(k + 1) + " of " + std::to_string(n) + ": " + t.photo.filename().string());
      try {
        const Image image = load_image(t.photo, 3);
        const detect::FacePlacement p = detect::place_face(image, t.photo.string(), std::nullopt);
        save_face_annotation(t.annotation, t.photo, p.fcp30);  // atomic
        ++placed;
        c.post([this, t, pts = p.fcp30] { queue_auto_placed(t.index, t.photo, pts); });
      } catch (const std::exception& e) {
        errors->push_back(e.what());  // one bad photo fails alone
      }
    }
    c.progress(1.0, "done");
    return [this, errors, placed, n] {
      std::string text = "auto-placed " + std::to_string(placed) + " of " + std::to_string(n) + " faces;  " +
                         state.queue.counter_text();
      state.messages.info(text);
      if (!errors->empty()) {
        std::string all;
        for (const std::string& e : *errors) all += (all.empty() ? "" : "\n") + e;
        state.messages.error("auto-place failed on " + std::to_string(errors->size()) + " face(s):\n" + all);
      }
    };
  });
  if (!started) state.messages.error("auto-place: wait for \"" + job.status().name + "\" to finish (or cancel it)");
}

void App::queue_export(const std::string& format, const fs::path& target) {
  // The open face's edits are part of what is exported: saved first, as moving on would.
  if (state.queue.current() >= 0 && state.face_dirty() && !queue_go(static_cast<std::size_t>(state.queue.current()))) return;
  std::vector<QueueExportFace> faces;
  for (const QueueItem& it : state.queue.items()) faces.push_back({it.photo, it.annotation});
  const std::string name = "Export " + std::to_string(faces.size()) + " faces (" + format + ")";
  const Schema* schema = state.schema;  // the schemas are immutable singletons: safe to read from the worker
  const bool started = job.start(name, [this, faces, format, target, schema](JobControl& c) -> JobApply {
    const QueueExportReport report = export_queue(faces, format, target, *schema,
                                                  [&c](std::size_t done, std::size_t total, const std::string& what) {
                                                    c.progress(static_cast<double>(done) / static_cast<double>(total), what);
                                                    return !c.cancelled();
                                                  });
    return [this, report, target] {
      state.messages.info("exported " + std::to_string(report.written) + " faces to " + target.string() +
                          (report.skipped ? " (" + std::to_string(report.skipped) + " incomplete skipped)" : ""));
      if (!report.errors.empty()) {
        std::string all;
        for (const std::string& e : report.errors) all += (all.empty() ? "" : "\n") + e;
        state.messages.error(all);
      }
    };
  });
  if (!started) state.messages.error("export: wait for \"" + job.status().name + "\" to finish (or cancel it)");
}

}  // namespace mien::gui

namespace mien::gui {

void App::open_startup_files(const std::vector<std::string>& files) {
  std::vector<fs::path> photos;
  std::error_code ec;
  for (const std::string& f : files)
    if (is_photo_file(f)) photos.emplace_back(f);
  // `mien a.jpg b.jpg c.jpg` and `mien FOLDER` are queues; one photo stays one face.
  for (const std::string& f : files) {
    if (fs::is_directory(f, ec)) {
      try {
        open_queue(FaceQueue::from_folder(f, *state.schema), "folder " + fs::path(f).filename().string());
      } catch (const std::exception& e) {
        state.messages.error(e.what());
      }
    } else if (photos.size() > 1 && is_photo_file(f)) {
      if (f == photos.front().string())
        open_queue(FaceQueue::from_photos(photos, *state.schema), std::to_string(photos.size()) + " photos");
    } else {
      open_path(f);
    }
  }
}

void App::register_queue_commands() {
  const auto in_queue = [this] { return !state.queue.empty() && state.view == View::annotate; };
  const auto has_queue = [this] { return !state.queue.empty(); };
  const auto add = [this](std::string name, std::string label, std::vector<Shortcut> keys,
                          std::function<void(const std::string&)> run, std::function<bool()> enabled) {
    commands.add({std::move(name), std::move(label), std::move(keys), std::move(run), std::move(enabled)});
  };
  add("queue.open-folder", "Open folder as queue...", {}, [this](const std::string& arg) {
    auto open = [this](const fs::path& dir) {
      try {
        open_queue(FaceQueue::from_folder(dir, *state.schema), "folder " + dir.filename().string());
      } catch (const std::exception& e) {
        state.messages.error(e.what());
      }
    };
    if (!arg.empty()) return open(arg);
    dialog.open("Open folder as queue", FileDialog::Mode::folder, {}, dialog_dir(), open);
  }, {});
  add("queue.open-training-set", "Open training set's photos as queue...", {}, [this](const std::string& arg) {
    auto open = [this](const fs::path& file) {
      try {
        const TrainingSet set = read_training_set(file, *state.schema);
        open_queue(FaceQueue::from_training_set(set, file, *state.schema), "training set " + file.filename().string());
      } catch (const std::exception& e) {
        state.messages.error(e.what());
      }
    };
    if (!arg.empty()) return open(arg);
    dialog.open("Open training set as queue", FileDialog::Mode::open, {".json"}, dialog_dir(), open);
  }, {});
  // PgDn/PgUp also step Teach; each applies in its own view (commands.h).
  add("queue.next", "Next face (saves this one)", {Shortcut{GLFW_KEY_PAGE_DOWN}, Shortcut{GLFW_KEY_J}},
      [this](const std::string&) { queue_step(+1); }, in_queue);
  add("queue.previous", "Previous face (saves this one)", {Shortcut{GLFW_KEY_PAGE_UP}, Shortcut{GLFW_KEY_K}},
      [this](const std::string&) { queue_step(-1); }, in_queue);
  add("queue.go", "Go to face N (1 = the first)", {}, [this](const std::string& arg) {
    const int n = std::atoi(arg.c_str());
    if (n < 1 || n > static_cast<int>(state.queue.size()))
      return state.messages.error("queue.go: expected 1 to " + std::to_string(state.queue.size()) + ", got '" + arg + "'");
    queue_go(static_cast<std::size_t>(n - 1));
  }, has_queue);
  add("queue.next-unfinished", "Next face not done", {}, [this](const std::string&) {
    if (auto i = state.queue.next_unfinished()) queue_go(*i);
    else state.messages.info("every face is done: " + state.queue.counter_text());
  }, has_queue);
  add("queue.review", "Mark this face reviewed", {}, [this](const std::string&) {
    const int cur = state.queue.current();
    if (cur < 0) return;
    if (!state.queue.toggle_reviewed(static_cast<std::size_t>(cur)))
      return state.messages.error("only a face with all " + std::to_string(state.schema->size()) + " points can be reviewed");
    // Reviewed is kept for the points on disk: unsaved points are saved first.
    if (state.face_dirty()) save_face();
    keep_queue_states();
  }, has_queue);
  add("queue.start-from", "New faces start from: nothing | previous | auto", {}, [this](const std::string& arg) {
    if (arg == "nothing" || arg.empty()) state.queue_start = QueueStart::nothing;
    else if (arg == "previous") state.queue_start = QueueStart::previous_face;
    else if (arg == "auto") state.queue_start = QueueStart::auto_place;
    else state.messages.error("queue.start-from: expected nothing, previous or auto, got '" + arg + "'");
  }, {});
  add("queue.auto-place-all", "Auto-place every face without points", {},
      [this](const std::string&) { queue_auto_place_all(); },
      [this] { return !state.queue.empty() && detect::detection_available(); });
  for (const char* format : {"pts", "tem", "csv", "set"}) {
    const bool folder = std::string(format) == "pts" || std::string(format) == "tem";
    const std::string label = folder ? std::string("Export every face as .") + format + " (folder)..."
                              : std::string(format) == "csv" ? "Export the queue as a London-style CSV..."
                                                             : "Export the queue as one training set...";
    add(std::string("queue.export-") + format, label, {}, [this, format, folder](const std::string& arg) {
      if (!arg.empty()) return queue_export(format, arg);
      if (folder)
        dialog.open("Export into folder", FileDialog::Mode::folder, {}, dialog_dir(),
                    [this, format](const fs::path& p) { queue_export(format, p); });
      else
        dialog.open("Export queue", FileDialog::Mode::save, {std::string(".") + (std::string(format) == "csv" ? "csv" : "json")},
                    dialog_dir(), [this, format](const fs::path& p) { queue_export(format, p); },
                    std::string(format) == "csv" ? "fcp30.csv" : "dataset.json");
    }, has_queue);
  }
  add("job.cancel", "Cancel the running task", {}, [this](const std::string&) { job.cancel(); },
      [this] { return job.running(); });
}

}  // namespace mien::gui
