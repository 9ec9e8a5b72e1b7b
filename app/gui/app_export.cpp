// App: export of the Mix view's frame (PNG) and of an animation from the neutral face to
// the sliders (a PNG sequence, then a GIF and an MP4 by ffmpeg, run through an argv).
// The frame maths (mien/animation.h) and the ffmpeg runner (mien/video_encoder.h) are
// the ones `mien animate` uses.
#include <algorithm>
#include <cstdio>
#include <memory>

#include "gui/app.h"
#include "mien/video_encoder.h"
#include "mien/animation.h"
#include "mien/error.h"
#include <nlohmann/json.hpp>

#include "mien/model.h"
#include "mien/synthesis.h"

namespace mien::gui {
namespace fs = std::filesystem;

void App::export_frame(const fs::path& path) {
  if (!state.mix_face().display.empty() && state.mix_complete() && state.model.model) {
    // The GPU holds the reduced copy of a very large photo (photo_preview.h): the
    // export is rendered at full size on the CPU, off the window's thread.
    auto photo = std::make_shared<const Image>(state.mix_face().image);  // the subject's neutral, as Mix
    std::shared_ptr<const ExpressionModel> model = model_from_json(state.model.model->to_json());
    const Shape points = state.mix_points();
    const EmotionVector emotion = MixPanel::shown_emotion(*this);
    SynthesisOptions options;
    options.warp = state.mix.warp;
    options.expression_texture = state.mix.expression_texture;
    const bool started = job.start("Export frame", [this, photo, model, points, emotion, options, path](JobControl& c) -> JobApply {
      c.progress(-1, "warping " + std::to_string(photo->width) + "x" + std::to_string(photo->height));
      const FaceRig rig = build_face_rig(points, photo->width, photo->height, options);
      save_png(path, render_face(*photo, rig, synthesize_face(rig, *model, emotion)));
      return [this, path] { state.messages.info("exported " + path.string()); };
    });
    if (!started) state.messages.error("export frame: wait for \"" + job.status().name + "\" to finish (or cancel it)");
    return;
  }
  state.stats.exclude_frame = true;  // this frame's time is the export's, not drawing
  try {
    gl::WarpRenderer& warp = warp_renderer();
    if (!live.update(warp, state.mix_face(), state.mix_points(), state.model, MixPanel::shown_emotion(*this), false))
      throw Error("nothing to export: " + live.problem());
    save_png(path, warp.read_back());
    state.messages.info("exported " + path.string());
  } catch (const std::exception& e) {
    state.messages.error(e.what());
  }
}

void App::export_animation(const fs::path& folder) {
  if (!state.mix_complete() || !state.model.model) {
    state.messages.error("nothing to animate: the face needs 30 points and a model");
    return;
  }
  // A background job on the CPU renderer (synthesis.h's render_face, which the GL warp
  // matches to 1 grey level): the window keeps drawing, a large photo is exported at
  // full size, and the job has its own copies of the photo, the points and the model.
  auto photo = std::make_shared<const Image>(state.mix_face().image);  // the subject's neutral, as Mix
  std::shared_ptr<const ExpressionModel> model = model_from_json(state.model.model->to_json());
  const Shape points = state.mix_points();
  const EmotionVector target = state.edit.mix;
  const int count = std::max(2, state.mix.export_frames);
  SynthesisOptions options;
  options.warp = state.mix.warp;
  options.expression_texture = state.mix.expression_texture;
  const bool ffmpeg = ffmpeg_available;
  const bool started = job.start("Export animation", [this, photo, model, points, target, count, options, ffmpeg,
                                                      folder](JobControl& c) -> JobApply {
    fs::create_directories(folder);
    const FaceRig rig = build_face_rig(points, photo->width, photo->height, options);
    // Linear from neutral to the sliders: frame k of N is the mixture times k / (N - 1).
    const auto emotions = animation_frames({EmotionVector{}, target}, count);
    const int frames = static_cast<int>(emotions.size());
    const double steps = frames + (ffmpeg ? 2 : 0);
    for (int k = 0; k < frames; ++k) {
      if (c.cancelled()) return {};
      c.progress(k / steps, "frame " + std::to_string(k + 1) + " of " + std::to_string(frames));
      const SynthesizedFace face = synthesize_face(rig, *model, emotions[static_cast<std::size_t>(k)]);
      char name[32];
      std::snprintf(name, sizeof name, "frame_%03d.png", k);
      save_png(folder / name, render_face(*photo, rig, face));
    }
    std::string done = "exported " + std::to_string(frames) + " frames to " + folder.string();
    if (ffmpeg) {
      const std::string pattern = (folder / "frame_%03d.png").string();
      int step = frames;
      for (const char* name : {"animation.gif", "animation.mp4"}) {
        if (c.cancelled()) return {};
        c.progress(step++ / steps, std::string("encoding ") + name);
        try {
          encode_video(pattern, 25.0, folder / name);  // atomic; ffmpeg's message on failure
          done += std::string(", ") + name;
        } catch (const Error& e) {
          done += std::string(" (") + e.what() + ")";
        }
      }
    } else {
      done += " (no GIF/video: ffmpeg is not on PATH)";
    }
    return [this, done] { state.messages.info(done); };
  });
  if (!started) state.messages.error("export animation: wait for \"" + job.status().name + "\" to finish (or cancel it)");
}

}  // namespace mien::gui
