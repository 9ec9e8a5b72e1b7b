// App: export of the Mix view's frame (PNG) and of an animation from the neutral face to
// the sliders (a PNG sequence, then a GIF and an MP4 by ffmpeg, run through an argv).
#include <algorithm>
#include <cstdio>

#include "gui/app.h"
#include "gui/run_program.h"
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

namespace {

/// ffmpeg's arguments for the GIF and the MP4 of a frame_%03d.png sequence in `folder`.
/// The GIF gets a palette made from the frames themselves (ffmpeg's default palette
/// bands skin badly); the MP4 is H.264 with even sides and yuv420p (what players accept).
std::vector<std::string> ffmpeg_args(const fs::path& folder, const std::string& filter, const std::string& pix_fmt,
                                     const fs::path& out) {
  std::vector<std::string> argv = {"ffmpeg", "-y", "-loglevel", "error", "-framerate", "25",
                                   "-i", (folder / "frame_%03d.png").string(), "-vf", filter};
  if (!pix_fmt.empty()) argv.insert(argv.end(), {"-pix_fmt", pix_fmt});
  argv.push_back(out.string());
  return argv;
}

}  // namespace

void App::export_animation(const fs::path& folder) {
  try {
    if (!state.face_complete() || !state.model.model)
      throw Error("nothing to animate: the face needs 30 points and a model");
    fs::create_directories(folder);
    gl::WarpRenderer& warp = warp_renderer();
    const int frames = std::max(2, state.mix.export_frames);
    for (int k = 0; k < frames; ++k) {
      const double t = static_cast<double>(k) / (frames - 1);
      EmotionVector e{};
      for (std::size_t i = 0; i < kEmotionCount; ++i) e[i] = state.edit.mix[i] * t;
      if (!live.update(warp, state.face, state.edit.points, state.model, e, false)) throw Error(live.problem());
      char name[32];
      std::snprintf(name, sizeof name, "frame_%03d.png", k);
      save_png(folder / name, warp.read_back());
    }
    std::string done = "exported " + std::to_string(frames) + " frames to " + folder.string();
    if (ffmpeg_available) {
      const auto gif = ffmpeg_args(folder, "split[a][b];[a]palettegen[p];[b][p]paletteuse", "", folder / "animation.gif");
      const auto mp4 = ffmpeg_args(folder, "scale=trunc(iw/2)*2:trunc(ih/2)*2", "yuv420p", folder / "animation.mp4");
      done += run_program(gif) == 0 ? ", animation.gif" : " (ffmpeg failed to make the GIF)";
      done += run_program(mp4) == 0 ? " and animation.mp4" : " (ffmpeg failed to make the MP4)";
    } else {
      done += " (no GIF/video: ffmpeg is not on PATH)";
    }
    state.messages.info(done);
  } catch (const std::exception& e) {
    state.messages.error(e.what());
  }
}

}  // namespace mien::gui
