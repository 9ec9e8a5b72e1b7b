// mien animate: an expression sequence on one face, from one emotion vector to another
// or along a path through several (a continuum for an experiment), as numbered PNG
// frames, a GIF or an MP4. The frames are animation.h's (the app's export uses the
// same), each rendered through the one synthesis entry point.
#include <stdlib.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "cli/args.h"
#include "cli/cli.h"
#include "cli/common.h"
#include "cli/json_output.h"
#include "cli/progress.h"
#include "mien/video_encoder.h"
#include "mien/animation.h"
#include "mien/batch_manifest.h"
#include "mien/emotion.h"
#include "mien/error.h"
#include "mien/model.h"
#include "mien/paths.h"

namespace fs = std::filesystem;

namespace mien::cli {
namespace {

/// A temporary folder for the frames of a video, removed with everything in it.
struct TemporaryFolder {
  fs::path path;
  TemporaryFolder() {
    std::string pattern = (fs::temp_directory_path() / "mien-animate-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw FileError(pattern, "cannot create a temporary folder for the frames");
    path = pattern;
  }
  ~TemporaryFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
};

std::vector<EmotionVector> keyframes_from(const ArgParser& p) {
  const int forms = p.has("emotion") + (p.has("from") || p.has("to")) + p.has("path");
  if (forms != 1)
    throw UsageError("give exactly one of --emotion E (from neutral to E), --from E1 --to E2, or --path 'E1;E2;...'");
  if (p.has("emotion")) return {EmotionVector{}, parse_emotion(*p.value("emotion"))};
  if (p.has("path")) {
    auto path = parse_emotion_list(*p.value("path"));
    if (path.size() < 2) throw UsageError("--path: give at least two emotion vectors separated by ';'");
    return path;
  }
  return {parse_emotion(p.value_or("from", "")), parse_emotion(p.required("to"))};
}

}  // namespace

int cmd_animate(const Args& args) {
  ArgParser p("animate",
              "Render an expression sequence on one face: from one emotion vector to another, or along a path "
              "through several, as PNG frames, a GIF or an MP4 (the last two through ffmpeg).");
  p.option("face", "IMG", "neutral face photo (default: the bundled face)")
      .option("fcp", "ANN", fcp_option_help(".json, .pts or .tem"))
      .option("model", "MODEL", "model file (default: " + std::string(kDefaultModel) + " in the asset directory)")
      .option("emotion", "E", "animate from neutral to E, e.g. happy=1 (what the app exports)")
      .option("from", "E", "start here (default neutral) ...")
      .option("to", "E", "... and end here")
      .option("path", "LIST", "or pass through several, separated by ';', e.g. 'neutral;happy=1;sad=1'")
      .option("frames", "N", "frames in all, first and last included (default 25)")
      .option("fps", "F", "frames per second of the GIF or MP4 (default 25)")
      .option("easing", "NAME", "timing of each segment: linear (default), ease-in-out, ease-in or ease-out")
      .option("warp", "triangles|smooth", warp_option_help())
      .option("output", "OUT", "OUT.gif, OUT.mp4, or a folder for frame_000.png, frame_001.png, ...", "o")
      .option("progress", "MODE", "auto (default), bar, lines or none");
  add_face_index_option(p);
  add_json_flag(p);
  p.epilog("Examples:\n  mien animate --emotion happy=1 -o smile.mp4\n"
           "  mien animate --face me.jpg --path 'neutral;happy=1;surprised=1' --frames 49 --easing ease-in-out -o me.gif\n"
           "  mien animate --from sad=1 --to happy=1 --frames 11 -o continuum/");
  if (!p.parse(args)) return 0;
  const fs::path out = p.required("output");
  const std::string ext = out.extension().string();
  const bool video = ext == ".gif" || ext == ".mp4";
  if (!video && !ext.empty() && !fs::is_directory(out))
    throw UsageError("--output " + out.string() + ": expected a .gif, a .mp4 or a folder for PNG frames");
  const auto keyframes = keyframes_from(p);
  const int frame_count = p.int_value("frames", 25);
  if (frame_count < 2 || frame_count > 10000) throw UsageError("--frames: expected 2 to 10000");
  const double fps = p.double_value("fps", 25.0);
  if (!(fps > 0.0 && fps <= 240.0)) throw UsageError("--fps: expected more than 0 and at most 240");
  const Easing easing = parse_easing(p.value_or("easing", "linear"));
  const SynthesisOptions synthesis = synthesis_options(p);
  const ProgressMode progress_mode = parse_progress_mode(p.value_or("progress", "auto"));
  // Refuse before rendering anything when the video cannot be made.
  if (video && !find_ffmpeg()) throw Error(out.string() + ": " + ffmpeg_missing_message());

  const std::string model_path = p.value_or("model", asset_path(kDefaultModel).string());
  const NeutralFace input = load_neutral_face(p);
  const auto model = load_model(model_path);
  const FaceRig rig = build_face_rig(input.points, input.image.width, input.image.height, synthesis);
  const auto emotions = animation_frames(keyframes, frame_count, easing);

  std::optional<TemporaryFolder> temporary;
  fs::path frame_dir = out;
  if (video) {
    temporary.emplace();
    frame_dir = temporary->path;
  } else {
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) throw FileError(out.string(), "cannot create the frame folder: " + ec.message());
  }
  Progress progress(progress_mode, "animate", emotions.size(), "frames");
  std::size_t foldover_frames = 0;
  double largest_move = 0;
  for (std::size_t k = 0; k < emotions.size(); ++k) {
    const SynthesizedFace face = synthesize_face(rig, *model, emotions[k]);
    foldover_frames += !face.foldovers.empty();
    largest_move = std::max(largest_move, face.largest_move_px);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%03zu.png", k);
    save_png(frame_dir / name, render_face(input.image, rig, face));
    // A video's frames live in a temporary folder the user never sees: name the video.
    progress.step(k + 1, video ? out.filename().string() + ", frame " + std::to_string(k + 1) : (frame_dir / name).string());
  }
  progress.finish();
  if (video) encode_video((frame_dir / "frame_%03d.png").string(), fps, out);
  if (foldover_frames)
    std::fprintf(stderr, "mien animate: warning: %zu frame(s) have triangles that fold over (points pass each other)\n",
                 foldover_frames);

  // The MP4 has even sides (video_encoder.h); the frames and the GIF the photo's own.
  const bool even_sides = video && ext == ".mp4";
  const int width = even_sides ? input.image.width / 2 * 2 : input.image.width;
  const int height = even_sides ? input.image.height / 2 * 2 : input.image.height;
  if (p.has("json")) {
    Json keys = Json::array();
    for (const auto& e : keyframes) keys.push_back(emotion_json(e));
    Json frames = Json::array();
    for (const auto& e : emotions) frames.push_back(emotion_json(e));
    print_json(Json{{"command", "animate"},
                    {"output", out.string()},
                    {"format", video ? ext.substr(1) : "png-frames"},
                    {"frames", emotions.size()},
                    {"fps", fps},
                    {"easing", std::string(easing_name(easing))},
                    {"width", width},
                    {"height", height},
                    {"face", input.files.image},
                    {"fcp", input.placed ? Json(placement_json(*input.placed)) : Json{{"source", "file"}, {"path", input.files.points}}},
                    {"model", model_path},
                    {"keyframes", std::move(keys)},
                    {"frame_emotions", std::move(frames)},
                    {"largest_move_px", largest_move}});
    return 0;
  }
  char format[64];
  if (video) std::snprintf(format, sizeof format, "%s at %g fps", ext == ".gif" ? "GIF" : "H.264 MP4", fps);
  else std::snprintf(format, sizeof format, "PNG frames");
  std::printf("wrote %s (%zu frames, %dx%d, %s easing, %s)\n", out.c_str(), emotions.size(), width, height,
              std::string(easing_name(easing)).c_str(), format);
  return 0;
}

}  // namespace mien::cli
