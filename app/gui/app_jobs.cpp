// App: the long tasks, run as background jobs (background_job.h) so the window keeps
// drawing: opening a large photo, Auto-place, training. The worker gets copies of what
// it needs and never touches the app's state; the apply, run on the UI thread by
// poll_jobs(), records the undo step and changes the state in one go.
#include <system_error>

#include "detect/face_placement.h"
#include "detect/landmark_detector.h"
#include "gui/app.h"
#include "gui/photo_preview.h"
#include "mien/error.h"

namespace mien::gui {
namespace fs = std::filesystem;

void App::poll_jobs() {
  const std::optional<JobOutcome> out = job.poll();
  if (!out) return;
  switch (out->kind) {
    case JobOutcome::Kind::done:
      // The apply has said what it did; the status bar shows no stale progress.
      break;
    case JobOutcome::Kind::cancelled:
      state.messages.info(out->name + ": cancelled");
      break;
    case JobOutcome::Kind::failed:
      if (out->name.rfind("Train ", 0) == 0) train_panel.last_error = out->error;  // the panel shows it too
      state.messages.error(out->name + ": " + out->error);
      break;
  }
}

void App::open_photo_in_background(const fs::path& photo, std::function<void()> then) {
  const Schema* schema = state.schema;
  const bool started = job.start("Open " + photo.filename().string(), [this, photo, schema, then](JobControl& c) -> JobApply {
    c.progress(-1, "decoding " + photo.filename().string());
    auto loaded = std::make_shared<LoadedFace>(load_face_from_photo(photo, *schema));
    if (c.cancelled()) return {};
    c.progress(0.8, "making the display copy");
    Image display = reduced_copy(loaded->doc.image);
    if (!display.empty()) {
      loaded->doc.display_factor = loaded->doc.image.width / display.width;
      loaded->doc.display = std::move(display);
    }
    c.progress(1.0, "opening");
    return [this, loaded, then] {
      open_face(std::move(*loaded));
      if (then) then();
    };
  });
  if (!started) state.messages.error("open " + photo.filename().string() + ": wait for \"" + job.status().name + "\"");
}

void App::auto_place_in_background() {
  if (!state.face.has_image()) return;
  // The worker reads its own copy of the photo: the open one may be replaced meanwhile.
  // A very large photo is searched in its display copy (dlib takes half a minute on
  // 64 megapixels, a second on the copy) and the points scaled back to the photo.
  const int factor = state.face.display.empty() ? 1 : state.face.display_factor;
  auto image = std::make_shared<Image>(convert_channels(state.face.shown(), 3));
  const fs::path photo = state.face.image_path;
  const bool started = job.start("Auto-place " + photo.filename().string(), [this, image, photo, factor](JobControl& c) -> JobApply {
    c.progress(-1, "finding the face (dlib)");
    detect::FacePlacement p = detect::place_face(*image, photo.filename().string(), std::nullopt);
    for (Vec2& q : p.fcp30) q *= static_cast<double>(factor);
    return [this, p, photo] {
      if (state.face.image_path != photo) return;  // another face was opened meanwhile
      record("auto-place points");
      state.edit.points = p.fcp30;
      state.annotate.selected = -1;
      state.annotate.replace = -1;
      points_changed();
      if (const int cur = state.queue.current(); cur >= 0 && state.queue.item(static_cast<std::size_t>(cur)).photo == photo)
        state.queue.mark_auto_placed(static_cast<std::size_t>(cur), p.fcp30.size());
      char score[32];
      std::snprintf(score, sizeof score, "%.2f", p.score);
      state.messages.info("auto-placed 30 points (dlib, confidence " + std::string(score) +
                          "): check them, drag any that are off");
    };
  });
  if (!started) state.messages.error("auto-place: wait for \"" + job.status().name + "\" to finish (or cancel it)");
}

}  // namespace mien::gui
