// App: the long tasks, run as background jobs (background_job.h) so the window keeps
// drawing: opening a large photo, Auto-place, training. The worker gets copies of what
// it needs and never touches the app's state; the apply, run on the UI thread by
// poll_jobs(), records the undo step and changes the state in one go.
#include <algorithm>
#include <cstdio>
#include <system_error>

#include "detect/face_placement.h"
#include "detect/landmark_detector.h"
#include "gui/app.h"
#include "gui/photo_preview.h"
#include "mien/error.h"
#include "mien/image_preview.h"
#include "mien/paths.h"
#include "mien/pixel_memory.h"

namespace mien::gui {
namespace fs = std::filesystem;
namespace {

/// A photo's pixel memory is faulted in ahead of its decode from this size on, and its
/// progress is this share of the open's bar (the decode the rest up to 0.9): at 192 MB
/// it takes 250-400 ms, the test photo's decode 130-170 ms, a 30 MB JPEG's 1.1 s.
constexpr double kReserveMinMb = 32.0;
constexpr double kReserveShare = 0.15;

}  // namespace

void App::poll_jobs() {
  const std::optional<JobOutcome> out = job.poll();
  if (!out) return;
  if (auto_place_when_loaded && !state.face.loading()) {
    auto_place_when_loaded = false;
    if (out->kind == JobOutcome::Kind::done && state.face.has_image() && state.edit.points.empty()) auto_place_in_background();
  }
  switch (out->kind) {
    case JobOutcome::Kind::done:
      // The apply has said what it did; the status bar shows no stale progress.
      break;
    case JobOutcome::Kind::cancelled:
      if (out->name.rfind("Open ", 0) == 0) close_loading_face();  // its preview goes too
      state.messages.info(out->name + ": cancelled");
      break;
    case JobOutcome::Kind::failed:
      if (out->name.rfind("Open ", 0) == 0) close_loading_face();
      if (out->name.rfind("Train ", 0) == 0) train_panel.last_error = out->error;  // the panel shows it too
      state.messages.error(out->name + ": " + out->error);
      break;
  }
}

void App::open_photo_in_background(const fs::path& photo, std::function<void()> then) {
  const Schema* schema = state.schema;
  // `then` runs once the face is open: when the preview lands (the user works on it from
  // then on), or with the photo when there is no preview.
  auto pending_then = std::make_shared<std::function<void()>>(std::move(then));
  auto preview_shown = std::make_shared<bool>(false);
  const bool started = job.start("Open " + photo.filename().string(), [this, photo, schema, pending_then, preview_shown](JobControl& c) -> JobApply {
    const std::string name = photo.filename().string();
    state.journal.drain();  // what the journal's thread was asked to write is on disk before it is read back
    c.progress(0.0, "reading " + name);
    const std::string bytes = read_file(photo);
    const ImageInfo info = read_image_info(bytes, photo.string());
    // The annotation first (checked against the header's size): the preview opens with it.
    auto loaded = std::make_shared<LoadedFace>(load_photo_annotation(photo, *schema, info.width, info.height));
    const bool large = std::max(info.width, info.height) > kDisplayMaxSide;
    if (large && info.format == ImageFormat::jpeg && !c.cancelled()) {
      // A JPEG decoded at 1/8 (libjpeg-turbo's DCT scaling): a quarter second for 64
      // megapixels, shown at once; the full decode replaces it. Pixel x of the preview
      // covers photo pixels [d x, d x + d), so the view, the points and the warp keep
      // working in the photo's pixels and nothing moves when the photo arrives.
      const int d = preview_denominator(info.width, info.height, kPreviewMaxSide);
      c.progress(0.0, "preview of " + name);
      try {
        auto preview = std::make_shared<LoadedFace>(*loaded);
        preview->doc.display = decode_jpeg_scaled(bytes, photo.string(), d);
        preview->doc.display_factor = d;
        preview->doc.loading_width = info.width;
        preview->doc.loading_height = info.height;
        c.post([this, preview, pending_then, preview_shown] {
          open_face(std::move(*preview));
          *preview_shown = true;
          if (*pending_then) (*pending_then)();
          *pending_then = {};
        });
      } catch (const Error&) {
        // No preview (a CMYK JPEG, a damaged scan): the full decode says what is wrong.
      }
    }
    // The full decode, the one every other path uses (stb_image, the same pixels as
    // `mien` on the command line). Progress: the part of the file read, which for a
    // JPEG is the part decoded.
    const double mb = static_cast<double>(bytes.size()) / 1e6;
    const bool png = info.format == ImageFormat::png;
    // The photo's pixel memory first, with its progress: on this VM faulting in 192 MB
    // of fresh memory takes 250-400 ms (mien/pixel_memory.h), which the decoder's own
    // allocation spent before its first row while the bar sat at 0. Freed here, the
    // same pages go to the decoder's allocation at once (20-25 ms).
    const int pixel_channels = std::max(1, info.channels);
    const double pixel_mb = static_cast<double>(info.width) * info.height * pixel_channels / 1e6;
    const double reserved_share = pixel_mb >= kReserveMinMb ? kReserveShare : 0.0;
    if (reserved_share > 0) {
      const Image reserved = allocate_image(info.width, info.height, pixel_channels, [&](double f) {
        char text[160];
        std::snprintf(text, sizeof text, "reserving memory for %s: %.0f of %.0f MB", name.c_str(), f * pixel_mb, pixel_mb);
        c.progress(png ? -1.0 : reserved_share * f, text);
        return !c.cancelled();
      });
      if (c.cancelled()) return {};
    }
    auto image = std::make_shared<Image>(decode_image(bytes, photo.string(), 0, [&](double f) {
      char text[160];
      if (png)  // read whole, then inflated: the fraction says nothing about the rest
        std::snprintf(text, sizeof text, "decoding %s (PNG %dx%d, %.1f MB: no progress until it is decoded)", name.c_str(),
                      info.width, info.height, mb);
      else
        std::snprintf(text, sizeof text, "decoding %s: %.1f of %.1f MB", name.c_str(), f * mb, mb);
      c.progress(png ? -1.0 : reserved_share + (0.9 - reserved_share) * f, text);
      return !c.cancelled();
    }));
    if (c.cancelled()) return {};
    c.progress(0.9, "making the display copy of " + name);
    auto display = std::make_shared<Image>(reduced_copy(*image));
    c.progress(1.0, "opening " + name);
    return [this, loaded, image, display, pending_then, preview_shown] {
      const int factor = display->empty() ? 1 : image->width / display->width;
      if (state.face.loading() && state.face.image_path == loaded->doc.image_path) {
        photo_arrived(std::move(*image), std::move(*display), factor);  // under the preview: points and view stay
        return;
      }
      if (*preview_shown) return;  // another face was opened over the preview: that one stays
      loaded->doc.image = std::move(*image);
      loaded->doc.display = std::move(*display);
      loaded->doc.display_factor = factor;
      open_face(std::move(*loaded));
      if (*pending_then) (*pending_then)();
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
      // Points placed by hand are replaced without a question (the step is one undo),
      // but the message says so: a walk-through lost a corrected face to Ctrl+D unawares.
      const std::size_t replaced = state.edit.points.size();
      record("auto-place points");
      state.edit.points = p.fcp30;
      state.annotate.selected = -1;
      state.annotate.replace = -1;
      points_changed();
      if (const int cur = state.queue.current(); cur >= 0 && state.queue.item(static_cast<std::size_t>(cur)).photo == photo)
        state.queue.mark_auto_placed(static_cast<std::size_t>(cur), p.fcp30.size());
      char score[32];
      std::snprintf(score, sizeof score, "%.2f", p.score);
      state.messages.info("auto-placed 30 points (dlib, confidence " + std::string(score) + ")" +
                          (replaced > 0 ? ", replacing the " + std::to_string(replaced) + " placed before (Ctrl+Z brings them back)"
                                        : std::string()) +
                          ": check them, drag any that are off");
    };
  });
  if (!started) state.messages.error("auto-place: wait for \"" + job.status().name + "\" to finish (or cancel it)");
}

}  // namespace mien::gui
