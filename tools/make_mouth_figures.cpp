// Remakes docs/figures/mouth_interior_before_after.png (opened mouths on London neutral
// faces and on the bundled astronaut, without and with the mouth-interior layer)
// and docs/figures/mouth_interior_london.png (18 more London faces, with the layer).
//
//   make_mouth_figures <data dir (data/)> <output dir (docs/figures)> [subject ...]
//
// Each row is one face: for each expression, the mouth region warped without the layer
// (the stretched lips the layer replaces) and with it. The expressions are the bundled
// model's surprised=1, fear=1 and happy=1, and an explicitly opened jaw (the lower lip
// points moved down by a quarter of the mouth width), so the figure shows a wide opening
// whatever the current model's prototypes do.

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "mien/defaults.h"
#include "mien/draw.h"
#include "mien/face_set.h"
#include "mien/annotation.h"
#include "mien/model.h"
#include "mien/paths.h"
#include "mien/schema.h"
#include "mien/synthesis.h"
#include "../tests/core/synthetic_face.h"  // open_jaw, shared with the tests

using namespace mien;

namespace {

/// A square crop around the mouth, scaled to `side` pixels (nearest neighbour, so the
/// pixels stay visible).
Image mouth_crop(const Image& image, const Shape& neutral, int side) {
  const Schema& s = Schema::fcp30();
  const Vec2 left = neutral[s.index_of("mouth.L.corner")], right = neutral[s.index_of("mouth.R.corner")];
  const double half = 0.95 * glm::distance(left, right);
  const Vec2 centre = 0.5 * (left + right) + Vec2{0, 0.35 * half};
  Image out(side, side, 3, 0);
  const Image rgb = convert_channels(image, 3);
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      const int sx = static_cast<int>(centre.x - half + (x + 0.5) * 2 * half / side);
      const int sy = static_cast<int>(centre.y - half + (y + 0.5) * 2 * half / side);
      if (sx < 0 || sy < 0 || sx >= rgb.width || sy >= rgb.height) continue;
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = rgb.at(sx, sy, c);
    }
  return out;
}

struct Case {
  std::string label;
  bool model;
  EmotionVector emotion;
};

void sheet(const std::vector<std::pair<Image, Shape>>& faces, const std::vector<std::string>& names,
           const ExpressionModel& model, const std::string& path, bool with_before, int tile) {
  const std::vector<Case> cases = {{"surprised=1", true, {0, 0, 0, 0, 1, 0}},
                                   {"fear=1", true, {0, 0, 0, 1, 0, 0}},
                                   {"happy=1", true, {1, 0, 0, 0, 0, 0}},
                                   {"jaw opened", false, {}}};
  const int label_h = 18, gap = 4;
  const int per_case = with_before ? 2 : 1;
  const int columns = 1 + per_case * static_cast<int>(cases.size());
  Image canvas(columns * (tile + gap), label_h + static_cast<int>(faces.size()) * (tile + gap), 3, 255);
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const int x = (1 + per_case * static_cast<int>(k)) * (tile + gap);
    draw::text(canvas, {x + 2.0, 4.0}, cases[k].label + (with_before ? ": without | with" : ""), 1.0, draw::kBlack);
  }
  draw::text(canvas, {2.0, 4.0}, "neutral", 1.0, draw::kBlack);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto& [photo, neutral] = faces[f];
    const int y = label_h + static_cast<int>(f) * (tile + gap);
    draw::blit(canvas, mouth_crop(photo, neutral, tile), 0, y);
    draw::text(canvas, {3.0, y + 3.0}, names[f], 1.0, draw::kWhite);
    const FaceRig rig = build_face_rig(neutral, photo.width, photo.height);
    FaceRig plain = rig;
    plain.options.mouth_interior = false;
    for (std::size_t k = 0; k < cases.size(); ++k) {
      const SynthesizedFace face =
          cases[k].model ? synthesize_face(rig, model, cases[k].emotion) : deform_face(rig, test::open_jaw(neutral, 0.25));
      int x = (1 + per_case * static_cast<int>(k)) * (tile + gap);
      if (with_before) {
        draw::blit(canvas, mouth_crop(render_face(photo, plain, face), neutral, tile), x, y);
        x += tile + gap;
      }
      draw::blit(canvas, mouth_crop(render_face(photo, rig, face), neutral, tile), x, y);
    }
  }
  save_png(path, canvas);
  std::printf("wrote %s\n", path.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: make_mouth_figures <data dir> <output dir> [subject ...]\n");
    return 2;
  }
  try {
    const std::string data = argv[1], out = argv[2];
    std::vector<std::string> subjects;
    for (int i = 3; i < argc; ++i) subjects.push_back(argv[i]);
    if (subjects.empty()) subjects = {"001", "006", "013", "025", "041", "069", "103", "140"};
    const auto model = load_model(asset_path(kDefaultModel));
    const FaceSet set = FaceSet::load(std::string(data) + "/london");
    std::vector<std::pair<Image, Shape>> faces;
    std::vector<std::string> names;
    faces.emplace_back(load_image(asset_path("faces/astronaut.png")), read_annotation(asset_path("faces/astronaut.fcp.json")).points);
    names.push_back("astronaut");
    for (const std::string& subject : subjects) {
      const FaceRecord* r = set.find(subject, "neutral", "dlib");
      if (!r) {
        std::fprintf(stderr, "make_mouth_figures: no dlib neutral record for subject %s\n", subject.c_str());
        return 1;
      }
      faces.emplace_back(load_image(set.image_path(*r)), r->points);
      names.push_back(subject);
    }
    sheet(faces, names, *model, out + "/mouth_interior_before_after.png", true, 150);
    // Many faces, with the layer only: the interior on every kind of face in the set.
    std::vector<std::pair<Image, Shape>> many;
    std::vector<std::string> many_names;
    const auto pairs = set.pairs("dlib");
    for (std::size_t k = 1; k < pairs.size() && many.size() < 18; k += 4) {
      many.emplace_back(load_image(set.image_path(*pairs[k].neutral)), pairs[k].neutral->points);
      many_names.push_back(pairs[k].neutral->subject);
    }
    sheet(many, many_names, *model, out + "/mouth_interior_london.png", false, 120);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_mouth_figures: %s\n", e.what());
    return 1;
  }
}
