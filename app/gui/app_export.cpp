// App: export of the Mix view's frame (PNG) and of an animation from the neutral face to
// the sliders (a PNG sequence, then a GIF and an MP4 by ffmpeg, run through an argv).
// The frame maths (mien/animation.h) and the ffmpeg runner (mien/video_encoder.h) are
// the ones `mien animate` uses.
#include <algorithm>
#include <cstdio>

#include "gui/app.h"
#include "mien/video_encoder.h"
#include "mien/animation.h"
#include "mien/error.h"

namespace mien::gui {
namespace fs = std::filesystem;

void App::export_frame(const fs::path& path) {
  try {
    gl::WarpRenderer& warp = warp_renderer();
    if (!live.update(warp, state.face, state.edit.points, state.model, MixPanel::shown_emotion(*this), false))
      throw Error("nothing to export: " + live.problem());
    save_png(path, warp.read_back());
    state.messages.info("exported " + path.string());
  } catch (const std::exception& e) {
    state.messages.error(e.what());
  }
}

void App::export_animation(const fs::path& folder) {
  try {
    if (!state.face_complete() || !state.model.model)
      throw Error("nothing to animate: the face needs 30 points and a model");
    fs::create_directories(folder);
    gl::WarpRenderer& warp = warp_renderer();
    // Linear from neutral to the sliders: frame k of N is the mixture times k / (N - 1).
    const auto emotions = animation_frames({EmotionVector{}, state.edit.mix}, std::max(2, state.mix.export_frames));
    const int frames = static_cast<int>(emotions.size());
    for (int k = 0; k < frames; ++k) {
      const EmotionVector& e = emotions[static_cast<std::size_t>(k)];
      if (!live.update(warp, state.face, state.edit.points, state.model, e, false)) throw Error(live.problem());
      char name[32];
      std::snprintf(name, sizeof name, "frame_%03d.png", k);
      save_png(folder / name, warp.read_back());
    }
    std::string done = "exported " + std::to_string(frames) + " frames to " + folder.string();
    if (ffmpeg_available) {
      const std::string pattern = (folder / "frame_%03d.png").string();
      for (const char* name : {"animation.gif", "animation.mp4"}) {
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
    state.messages.info(done);
  } catch (const std::exception& e) {
    state.messages.error(e.what());
  }
}

}  // namespace mien::gui
