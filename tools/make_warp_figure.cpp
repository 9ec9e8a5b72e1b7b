// Remakes docs/figures/warp_triangles_vs_smooth.png: the same expressions on London
// neutral faces warped with --warp triangles and --warp smooth side by side, so the
// creases of the piecewise-affine warp (straight bends along the 90-triangle mesh's
// edges across cheeks and chin) can be compared with the smooth field.
//
//   make_warp_figure DATA_DIR OUT.png [SUBJECT ...]     (default subjects 001 034)
//
// Each row: one subject; columns: neutral, then for surprised=1 and fear=1 the
// triangle warp and the smooth warp, cropped to the face at 1:1 scale so the creases
// are not averaged away. Uses the default model and the dlib FCP rows.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "mien/defaults.h"
#include "mien/draw.h"
#include "mien/error.h"
#include "mien/face_set.h"
#include "mien/image.h"
#include "mien/model.h"
#include "mien/paths.h"
#include "mien/synthesis.h"

using namespace mien;

namespace {

/// A w x h window of the image at (x, y), clamped into it.
Image crop(const Image& img, int x, int y, int w, int h) {
  x = std::clamp(x, 0, std::max(0, img.width - w));
  y = std::clamp(y, 0, std::max(0, img.height - h));
  Image out(w, h, img.channels, 255);
  for (int j = 0; j < h && y + j < img.height; ++j)
    for (int i = 0; i < w && x + i < img.width; ++i)
      for (int c = 0; c < img.channels; ++c) out.at(i, j, c) = img.at(x + i, y + j, c);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s DATA_DIR OUT.png [SUBJECT ...]\n", argv[0]);
    return 2;
  }
  try {
    const FaceSet london = FaceSet::load(std::string(argv[1]) + "/london");
    std::vector<std::string> subjects;
    for (int a = 3; a < argc; ++a) subjects.emplace_back(argv[a]);
    if (subjects.empty()) subjects = {"001", "034"};
    const auto model = load_model(asset_path(kDefaultModel));
    const struct {
      const char* label;
      EmotionVector emotion;
    } expressions[] = {{"surprised=1", {0, 0, 0, 0, 1, 0}}, {"fear=1", {0, 0, 0, 1, 0, 0}}};

    // Tiles: the face from the brows to below the chin, 1:1.
    const int tile_w = 280, tile_h = 340, pad = 6, label_h = 22, header_h = 30;
    const int cols = 5;
    Image sheet(pad + cols * (tile_w + pad), header_h + static_cast<int>(subjects.size()) * (tile_h + label_h + pad) + pad,
                3, 255);
    draw::text(sheet, {static_cast<double>(pad), 8.0},
               "--warp triangles vs --warp smooth (model " + model->kind() + ", London faces, 1:1 crops)", 2.0,
               draw::kBlack);
    for (std::size_t r = 0; r < subjects.size(); ++r) {
      const FaceRecord* neutral = london.find(subjects[r], "neutral", "dlib");
      if (!neutral) throw DataError("london: no dlib neutral row for subject " + subjects[r]);
      const Image photo = load_image(london.image_path(*neutral), 3);
      double x0 = 1e9, x1 = -1e9, y0 = 1e9;
      for (Vec2 p : neutral->points) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y);
      const int cx = static_cast<int>(0.5 * (x0 + x1) - tile_w / 2.0), cy = static_cast<int>(y0 - 0.12 * tile_h);
      std::vector<std::pair<std::string, Image>> tiles = {{subjects[r] + " neutral", photo}};
      for (const auto& e : expressions)
        for (WarpMode mode : {WarpMode::triangles, WarpMode::smooth}) {
          const FaceRig rig = build_face_rig(neutral->points, photo.width, photo.height, {mode, true});
          const SynthesizedFace face = synthesize_face(rig, *model, e.emotion);
          if (!face.foldovers.empty())
            std::fprintf(stderr, "note: %s %s %s: %zu fold-over(s)\n", subjects[r].c_str(), e.label,
                         std::string(warp_mode_name(mode)).c_str(), face.foldovers.size());
          tiles.emplace_back(std::string(e.label) + " " + std::string(warp_mode_name(mode)), render_face(photo, rig, face));
        }
      for (std::size_t c = 0; c < tiles.size(); ++c) {
        const int x = pad + static_cast<int>(c) * (tile_w + pad);
        const int y = header_h + static_cast<int>(r) * (tile_h + label_h + pad);
        draw::blit(sheet, crop(tiles[c].second, cx, cy, tile_w, tile_h), x, y);
        const double w = draw::text_width(tiles[c].first, 2.0);
        draw::text(sheet, {x + (tile_w - w) / 2, static_cast<double>(y + tile_h + 4)}, tiles[c].first, 2.0,
                   draw::kBlack);
      }
    }
    save_png(argv[2], sheet);
    std::printf("wrote %s (%dx%d)\n", argv[2], sheet.width, sheet.height);
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "make_warp_figure: %s\n", e.what());
    return 1;
  }
}
