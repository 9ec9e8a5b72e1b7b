// mien sheet: a contact sheet like the paper's Figure 2 for one model, rendered from a
// neutral face (default: the bundled one) with core's pipeline:
// load_model -> synthesize -> build_face_mesh -> warp_image, tiles composed into one PNG.
//   row 1: the six expressions at 1.0       (Figure 2a / 2c)
//   row 2: happy at 1.0 ... 0.6, neutral    (Figure 2b)
//   row 3: the five mixtures of Figure 2d at (1, 1)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "cli/args.h"
#include "cli/cli.h"
#include "cli/common.h"
#include "mien/annotation.h"
#include "mien/draw.h"
#include "mien/image.h"
#include "mien/mesh.h"
#include "mien/synthesis.h"
#include "mien/model.h"
#include "mien/paths.h"
#include "mien/warp.h"

namespace mien::cli {
namespace {

struct Tile {
  std::string label;
  EmotionVector emotion{};
};

EmotionVector mix(const char* a, double va, const char* b = nullptr, double vb = 0.0) {
  EmotionVector e{};
  e[static_cast<std::size_t>(emotion_index(a))] = va;
  if (b) e[static_cast<std::size_t>(emotion_index(b))] = vb;
  return e;
}

std::vector<std::vector<Tile>> figure2_rows() {
  std::vector<Tile> six, degrees, mixtures;
  for (auto name : kEmotionNames) six.push_back({std::string(name), mix(std::string(name).c_str(), 1.0)});
  for (double t : {1.0, 0.9, 0.8, 0.7, 0.6}) {
    char label[32];
    std::snprintf(label, sizeof label, "happy %.1f", t);
    degrees.push_back({label, mix("happy", t)});
  }
  degrees.push_back({"neutral", EmotionVector{}});
  const char* pairs[5][2] = {{"happy", "sad"}, {"sad", "angry"}, {"angry", "fear"}, {"fear", "surprised"},
                             {"happy", "surprised"}};
  for (auto& p : pairs) mixtures.push_back({std::string(p[0]) + "+" + p[1], mix(p[0], 1.0, p[1], 1.0)});
  return {six, degrees, mixtures};
}

/// Square crop around the landmarks (they cover brows to mouth; the crop adds the
/// forehead, chin and cheeks), clamped to the image. Returns x0, y0, side in pixels.
std::array<int, 3> face_crop(const Shape& pts, const Image& img) {
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (Vec2 p : pts) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1) + 0.08 * (y1 - y0);
  const double side = std::min<double>({1.7 * std::max(x1 - x0, y1 - y0), static_cast<double>(img.width),
                                        static_cast<double>(img.height)});
  const int s = static_cast<int>(side);
  const int x = std::clamp(static_cast<int>(cx - side / 2), 0, img.width - s);
  const int y = std::clamp(static_cast<int>(cy - side / 2), 0, img.height - s);
  return {x, y, s};
}

/// Area-averaging downscale of a square crop to `size` x `size` (box filter: each
/// output pixel averages the source pixels its footprint covers, fractionally).
Image crop_and_scale(const Image& img, std::array<int, 3> crop, int size) {
  Image out(size, size, img.channels);
  const double f = static_cast<double>(crop[2]) / size;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double sx0 = crop[0] + x * f, sy0 = crop[1] + y * f;
      for (int c = 0; c < img.channels; ++c) {
        double sum = 0.0, wsum = 0.0;
        for (int yy = static_cast<int>(sy0); yy < static_cast<int>(std::ceil(sy0 + f)); ++yy)
          for (int xx = static_cast<int>(sx0); xx < static_cast<int>(std::ceil(sx0 + f)); ++xx) {
            const double wx = std::min<double>(xx + 1, sx0 + f) - std::max<double>(xx, sx0);
            const double wy = std::min<double>(yy + 1, sy0 + f) - std::max<double>(yy, sy0);
            if (wx <= 0 || wy <= 0) continue;
            sum += wx * wy * img.at(std::min(xx, img.width - 1), std::min(yy, img.height - 1), c);
            wsum += wx * wy;
          }
        out.at(x, y, c) = static_cast<std::uint8_t>(std::lround(wsum > 0 ? sum / wsum : 0.0));
      }
    }
  return out;
}

}  // namespace

int cmd_sheet(const Args& args) {
  ArgParser p("sheet", "Render a contact sheet like the paper's Figure 2 for one model: the six expressions, five "
                       "degrees of happy and five mixtures, warped from a neutral face.");
  p.option("model", "MODEL", "model file (default: " + std::string(kDefaultModel) + " in the asset directory)")
      .option("face", "IMG", "neutral face photo (default: the bundled face)")
      .option("fcp", "ANN", fcp_option_help(".json, .pts or .tem"))
      .option("tile", "PX", "tile side in pixels (default 192)")
      .option("backend", "cpu|gl", "warp on the CPU (default) or the GPU")
      .option("warp", "triangles|smooth", warp_option_help())
      .flag("no-texture", texture_option_help())
      .flag("points", "mark the synthesized FCPs on each tile")
      .option("output", "OUT.png", "the PNG to write", "o")
      .epilog("Example: mien sheet --model assets/models/additive.json -o docs/figures/sheet_additive.png");
  add_face_index_option(p);
  if (!p.parse(args)) return 0;
  const std::string out = p.required("output");
  require_extension(out, ".png", "--output");
  const std::string model_path = p.value_or("model", asset_path(kDefaultModel).string());
  const int tile = p.int_value("tile", 192);
  if (tile < 32 || tile > 1024) throw UsageError("--tile must be between 32 and 1024 pixels");
  const Backend backend = parse_backend(p.value_or("backend", "cpu"));
  const FaceFiles files = face_files(p);
  refuse_outputs_over_inputs({{"--output", out}},
                             {{"--face", files.image}, {"--fcp", files.points}, {"--model", model_path}});

  const NeutralFace input = load_neutral_face(p, 3);
  const Image& face = input.image;
  const Shape& neutral = input.points;
  const auto model = load_model(model_path);
  const FaceRig rig = build_face_rig(neutral, face.width, face.height, synthesis_options(p));
  const auto crop = face_crop(neutral, face);

  const auto rows = figure2_rows();
  const int label_h = 22, pad = 6, header_h = 30, cols = 6;
  const int width = pad + cols * (tile + pad);
  const int height = header_h + static_cast<int>(rows.size()) * (tile + label_h + pad) + pad;
  Image sheet(width, height, 3, 255);
  const std::string title = "mien sheet: model " + model->kind() + " (" +
                            std::filesystem::path(model_path).filename().string() + ")";
  draw::text(sheet, {static_cast<double>(pad), 8.0}, title, 2.0, draw::kBlack);

  std::size_t folded = 0;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < rows[r].size(); ++c) {
      const Tile& t = rows[r][c];
      const SynthesizedFace synthesized = synthesize_face(rig, *model, t.emotion);
      const Shape& expressive = synthesized.points;
      folded += synthesized.foldovers.size();
      Image warped = render_on(backend, face, rig, synthesized);
      if (p.has("points"))
        for (Vec2 q : expressive) draw::disc(warped, q, 2.0, draw::kYellow);
      const int x = pad + static_cast<int>(c) * (tile + pad);
      const int y = header_h + static_cast<int>(r) * (tile + label_h + pad);
      draw::blit(sheet, crop_and_scale(warped, crop, tile), x, y);
      const double w = draw::text_width(t.label, 2.0);
      draw::text(sheet, {x + (tile - w) / 2, static_cast<double>(y + tile + 4)}, t.label, 2.0, draw::kBlack);
    }
  }
  save_png(out, sheet);
  std::printf("wrote %s (%dx%d, model %s, %zu tiles%s)\n", out.c_str(), sheet.width, sheet.height,
              model->kind().c_str(), rows[0].size() + rows[1].size() + rows[2].size(),
              folded ? (", " + std::to_string(folded) + " folded triangle(s) in total").c_str() : "");
  return 0;
}

}  // namespace mien::cli
