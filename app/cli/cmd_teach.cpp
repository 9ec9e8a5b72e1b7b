// mien teach: one step of the Teach view rendered headless into a PNG (an OSMesa
// context renders the same ImGui page the app shows), for slides.
#include <cstdio>
#include <string>

#include "cli/args.h"
#include "cli/cli.h"
#include "cli/common.h"
#include "gl/osmesa_context.h"
#include "gui/teach_offscreen.h"
#include "mien/emotion.h"
#include "mien/paths.h"

namespace mien::cli {

int cmd_teach(const Args& args) {
  ArgParser p("teach", "Render one step of the Teach view (the method walked through) into a PNG, headless.");
  p.option("step", "N", "1 points, 2 frame, 3 network, 4 rbn1 vs rbn2 vs additive, 5 displacements, 6 warp")
      .option("model", "M", "expression model (default: the bundled default model)")
      .option("face", "IMG", "face photo (default: the bundled face)")
      .option("fcp", "ANN", fcp_option_help(".json, .pts or .tem"))
      .option("emotion", "E", "sliders, e.g. happy=0.8,surprised=0.4 (default happy=0.8)")
      .option("size", "WxH", "page size in pixels (default 1280x800)")
      .option("triangle", "T", "step 6: the triangle to inspect (default: the one that moves most)")
      .option("sigma", "S", "step 3: the RBF width to try (default: the model's own)")
      .flag("presenter", "presenter mode: larger text")
      .option("output", "OUT.png", "the PNG to write", "o");
  if (!p.parse(args)) return 0;
  const std::string out = p.required("output");
  require_extension(out, ".png", "--output");
  const int step = p.int_value("step", 0);
  if (step < 1 || step > gui::kTeachSteps) throw UsageError("--step: expected 1 to 6");
  int width = 1280, height = 800;
  if (auto s = p.value("size")) {
    if (std::sscanf(s->c_str(), "%dx%d", &width, &height) != 2 || width < 320 || height < 240 || width > 4096 || height > 4096)
      throw UsageError("--size: expected WxH between 320x240 and 4096x4096, got '" + *s + "'");
  }
  const EmotionVector emotion = parse_emotion(p.value_or("emotion", "happy=0.8"));
  const std::string model_path = p.value_or("model", asset_path(kDefaultModel).string());
  const NeutralFace face = load_neutral_face(p, 0);
  const auto model = load_model(model_path);

  gui::TeachSettings settings;
  settings.step = step;
  settings.presenter = p.has("presenter");
  settings.picked_triangle = p.int_value("triangle", -1);
  settings.sigma = p.double_value("sigma", 0.0);
  if (settings.sigma < 0) throw UsageError("--sigma: expected a positive width");

  gui::TeachInputs in;
  in.photo = &face.image;
  in.photo_revision = 1;
  in.neutral = &face.points;
  in.model = model.get();
  in.model_label = std::filesystem::path(model_path).filename().string();
  in.emotion = emotion;

  gl::OsMesaContext context;  // throws GlUnavailable (exit 1) with the reason
  const Image page = gui::render_teach_page(in, settings, width, height);
  save_png(out, convert_channels(page, 3));
  std::printf("wrote %s (step %d: %s, %dx%d)\n", out.c_str(), step, gui::teach_step_title(step), width, height);
  return 0;
}

}  // namespace mien::cli
