// The expression texture (expression_texture.h): folds and wrinkles drawn over the
// warp, deepened by how far the FCPs moved.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "mien/annotation.h"
#include "mien/defaults.h"
#include "mien/emotion.h"
#include "mien/expression_texture.h"
#include "mien/face_frame.h"
#include "mien/face_set.h"
#include "mien/model.h"
#include "mien/paths.h"
#include "mien/synthesis.h"
#include "test_common.h"
#include "core/emotion_vectors.h"

using namespace mien;

namespace {

using mien::test::single;

/// Sum of the layer's alpha, in units of one fully opaque pixel: how much ink it has.
/// folds_only: only the folds' black and white pixels (not the raised lids' colours).
double ink(const ImageLayer& layer, bool folds_only = false) {
  double sum = 0;
  for (int y = 0; y < layer.rgba.height; ++y)
    for (int x = 0; x < layer.rgba.width; ++x) {
      const int r = layer.rgba.at(x, y, 0);
      if (folds_only && !((r == 0 || r == 255) && layer.rgba.at(x, y, 1) == r && layer.rgba.at(x, y, 2) == r)) continue;
      sum += layer.rgba.at(x, y, 3) / 255.0;
    }
  return sum;
}

struct BundledFace {
  Image photo;
  Shape points;
};

BundledFace bundled_face() {
  const Annotation a = read_annotation(asset_path(kDefaultFacePoints));
  return {load_image(asset_path(kDefaultFace)), a.points};
}

}  // namespace

TEST_CASE("expression texture: nothing at the neutral face, nothing when switched off") {
  const BundledFace face = bundled_face();
  const auto model = load_model(asset_path(kDefaultModel));
  const FaceRig rig = build_face_rig(face.points, face.photo.width, face.photo.height);
  const FoldDepths none = measure_fold_depths(rig.neutral, rig.neutral);
  CHECK_FALSE(none.any());
  CHECK(draw_expression_texture(face.photo, rig, deform_face(rig, rig.neutral)).empty());
  const SynthesizedFace neutral = synthesize_face(rig, *model, EmotionVector{});
  CHECK(expression_texture_layer(face.photo, rig, neutral).empty());
  // The whole rendering at all sliders 0 is the photo through the warp, unchanged.
  CHECK(render_face(face.photo, rig, neutral) == warp_image(face.photo, rig.mesh.vertices, neutral.moved,
                                                            rig.mesh.triangles));

  SynthesisOptions off;
  off.expression_texture = false;
  const FaceRig plain = build_face_rig(face.points, face.photo.width, face.photo.height, off);
  for (std::size_t e = 0; e < kEmotionCount; ++e) {
    CAPTURE(kEmotionNames[e]);
    const SynthesizedFace s = synthesize_face(rig, *model, single(e, 1.0));
    CHECK_FALSE(expression_texture_layer(face.photo, rig, s).empty());
    CHECK(expression_texture_layer(face.photo, plain, synthesize_face(plain, *model, single(e, 1.0))).empty());
  }
  // Off: render_face is the warp and the mouth interior alone, as before the texture.
  const SynthesizedFace angry = synthesize_face(plain, *model, single(2, 1.0));
  Image expected = warp_image(face.photo, plain.mesh.vertices, angry.moved, plain.mesh.triangles);
  composite_layer(expected, mouth_interior_layer(face.photo, plain, angry));
  CHECK(render_face(face.photo, plain, angry) == expected);
  CHECK(render_face(face.photo, rig, angry) != expected);
}

TEST_CASE("expression texture: each emotion deepens its own folds (bundled model, bundled face)") {
  const BundledFace face = bundled_face();
  const auto model = load_model(asset_path(kDefaultModel));
  const FaceRig rig = build_face_rig(face.points, face.photo.width, face.photo.height);
  const auto depths = [&](std::size_t e) {
    return measure_fold_depths(rig.neutral, synthesize_face(rig, *model, single(e, 1.0)).points);
  };
  const FoldDepths happy = depths(0), sad = depths(1), angry = depths(2), fear = depths(3), surprised = depths(4),
                   disgusted = depths(5);
  // The signature folds at the apex (Ekman & Friesen): anger's frown, surprise's
  // forehead, disgust's nose, the smile's crow's feet and nasolabial folds, sad's
  // lowered corners and raised inner brows.
  CHECK(angry.frown == doctest::Approx(1.0));
  CHECK(angry.chin > 0.9);      // AU17 + AU23 push the lower lip up
  for (double d : angry.forehead) CHECK(d == 0.0);
  for (double d : surprised.forehead) CHECK(d == doctest::Approx(1.0));
  CHECK(surprised.frown < 0.05);  // 1.2 AU1's slight inward pull (0.024 base) just reaches the frown's ramp
  CHECK(surprised.corners_down == 0.0);  // the jaw takes the corners down, not AU15
  CHECK(disgusted.nose == doctest::Approx(1.0));
  CHECK(disgusted.nasolabial == doctest::Approx(1.0));
  CHECK(happy.smile > 0.9);
  CHECK(happy.nasolabial > 0.9);
  CHECK(happy.nose == 0.0);  // the lip rises with the corners: no nose wrinkles
  CHECK(happy.frown < 0.1);  // the London smiles draw the inner brows in a little
  CHECK(sad.corners_down == doctest::Approx(1.0));
  CHECK(sad.forehead[4] > 0.9);  // AU1: the inner brows rise, the outer ends do not
  CHECK(sad.forehead[5] > 0.9);
  CHECK(sad.forehead[0] == 0.0);
  CHECK(sad.forehead[9] == 0.0);
  CHECK(sad.smile == 0.0);
  CHECK(fear.forehead[3] > 0.3);
  CHECK(fear.frown > 0.2);
  for (const FoldDepths* f : {&happy, &surprised}) CHECK(f->chin == 0.0);
}

TEST_CASE("expression texture: grows monotonically along every slider, stays inside the face") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const auto model = load_model(asset_path(kDefaultModel));
  const FaceSet london = FaceSet::load(*data / "london");
  const auto pairs = london.pairs("dlib");
  REQUIRE(pairs.size() == 69);
  int layers = 0;
  // Every sixth subject: 12 faces x 6 emotions x 11 slider values.
  for (std::size_t k = 0; k < pairs.size(); k += 6) {
    const FacePair& pair = pairs[k];
    CAPTURE(pair.neutral->subject);
    const Image photo = load_image(london.image_path(*pair.neutral));
    const FaceRig rig = build_face_rig(pair.neutral->points, photo.width, photo.height);
    const FaceFrame frame = FaceFrame::of(rig.neutral);
    for (std::size_t e = 0; e < kEmotionCount; ++e) {
      CAPTURE(kEmotionNames[e]);
      double previous = 0, previous_drawn = 0;
      for (int step = 0; step <= 10; ++step) {
        const double t = kEmotionRange.max * step / 10.0;
        CAPTURE(t);
        const SynthesizedFace face = synthesize_face(rig, *model, single(e, t));
        const ImageLayer layer = expression_texture_layer(photo, rig, face);
        if (step == 0) CHECK(layer.empty());
        // Monotone: each depth is a non-decreasing ramp of one motion, and the authored
        // emotions' motions grow with the slider, so the folds' ink (drawn without the
        // photo, which only masks and deepens them) never falls back (1% slack: the fold
        // limiter may hold a point back, test_plausible_range). Happy's degrees are five
        // measured smile groups whose shapes differ a little: its ink falls by up to
        // 3.1% from 0.9 to 1 (London 001, 131), so 5% there.
        const double drawn = ink(draw_expression_texture(Image{}, rig, face));
        CHECK(drawn >= previous_drawn * (e == 0 ? 0.95 : 0.99));
        previous_drawn = std::max(previous_drawn, drawn);
        // On the photo, forehead lines that rise under a fringe are masked (London 143's
        // surprise loses 8% of its ink from 0.9 to 1, 045's 4%): 12% slack there. The
        // raised lids are left out: they give way to the lower-lid FCPs' own rise
        // (test_texture_photo.cpp).
        const double amount = ink(layer, true);
        CHECK(amount >= previous * (e == 0 ? 0.95 : 0.88));
        previous = std::max(previous, amount);
        if (layer.empty()) continue;
        ++layers;
        // Inside the face: the stated box, in the synthesized face's frame.
        const Shape n = FaceFrame::of(face.points).to_normalized(face.points);
        const double width = n[9].x - n[0].x;
        double lowest_lip = 1e9;
        for (int i = 18; i < 30; ++i) lowest_lip = std::min(lowest_lip, n[i].y);
        const FaceFrame sframe = FaceFrame::of(face.points);
        int outside = 0;
        for (int y = 0; y < layer.rgba.height; ++y)
          for (int x = 0; x < layer.rgba.width; ++x) {
            if (layer.rgba.at(x, y, 3) == 0) continue;
            const Vec2 p = sframe.to_normalized(Vec2{layer.x + x + 0.5, layer.y + y + 0.5});
            outside += p.x < n[0].x - 0.15 * width || p.x > n[9].x + 0.15 * width || p.y > 1.0 + 2.6 ||
                       p.y < lowest_lip - 0.8;
          }
        CHECK(outside == 0);
        CHECK(layer.x >= 0);
        CHECK(layer.y >= 0);
        CHECK(layer.x + layer.rgba.width <= photo.width);
        CHECK(layer.y + layer.rgba.height <= photo.height);
      }
      CHECK(previous > 0);  // every emotion at its apex draws some fold
      (void)frame;
    }
  }
    // The ramps start above a small motion and the degree curves are weak below 0.6
  // (section 2 of docs/evaluation.md), so the lowest slider values may draw nothing.
  CHECK(layers >= 12 * 6 * 5);
}

TEST_CASE("expression texture: the folds are where the Action Units put them") {
  const BundledFace face = bundled_face();
  const auto model = load_model(asset_path(kDefaultModel));
  const FaceRig rig = build_face_rig(face.points, face.photo.width, face.photo.height);
  const FaceFrame frame = FaceFrame::of(rig.neutral);
  struct Box {
    double x0, x1, y0, y1;  // the neutral face's normalized frame: eye line y = 1
  };
  const Box glabella{-0.35, 0.35, 1.1, 1.9}, forehead{-2.0, 2.0, 2.0, 3.6}, nose{-0.4, 0.4, 0.45, 1.1},
      below_corners{-1.0, 1.0, -1.4, -0.85};
  const auto ink_in = [&](std::size_t e, const Box& b) {
    const ImageLayer layer = expression_texture_layer(face.photo, rig, synthesize_face(rig, *model, single(e, 1.0)));
    double sum = 0;
    for (int y = 0; y < layer.rgba.height; ++y)
      for (int x = 0; x < layer.rgba.width; ++x) {
        if (layer.rgba.at(x, y, 0) == 255) continue;  // shadows only (black, or tinted on a photo)
        const Vec2 p = frame.to_normalized(Vec2{layer.x + x + 0.5, layer.y + y + 0.5});
        if (p.x >= b.x0 && p.x <= b.x1 && p.y >= b.y0 && p.y <= b.y1) sum += layer.rgba.at(x, y, 3) / 255.0;
      }
    return sum;
  };
  constexpr std::size_t happy = 0, sad = 1, angry = 2, surprised = 4, disgusted = 5;
  // Anger's frown between the brows; surprise's lines across the forehead (anger has
  // none); disgust's wrinkled nose (the smile and surprise leave it smooth); sad's
  // lowered corners.
  CHECK(ink_in(angry, glabella) > 30);
  CHECK(ink_in(angry, glabella) > 5 * ink_in(happy, glabella));
  CHECK(ink_in(angry, glabella) > 5 * ink_in(surprised, glabella));
  CHECK(ink_in(surprised, forehead) > 80);  // thin, broken lines (127 here; 200+ when they were ruled)
  CHECK(ink_in(angry, forehead) == 0.0);
  CHECK(ink_in(happy, forehead) == 0.0);
  CHECK(ink_in(disgusted, nose) > 50);
  CHECK(ink_in(happy, nose) == 0.0);
  CHECK(ink_in(surprised, nose) == 0.0);
  CHECK(ink_in(sad, below_corners) > 20);
  CHECK(ink_in(sad, below_corners) > 5 * ink_in(happy, below_corners));
}

TEST_CASE("expression texture: lowered brows darken the eyes under them, raised lips deepen the nose's wings") {
  const BundledFace face = bundled_face();
  const auto model = load_model(asset_path(kDefaultModel));
  const FaceRig rig = build_face_rig(face.points, face.photo.width, face.photo.height);
  const FaceFrame frame = FaceFrame::of(rig.neutral);
  const Shape n = frame.to_normalized(rig.neutral);
  struct Box {
    double x0, x1, y0, y1;  // the neutral face's normalized frame: eye line y = 1
  };
  // Each eye from corner to corner, from just under its upper lid's FCP to the lid's
  // crease above it (under the brow), and the wings of the nose beside the nostrils.
  const std::array<Box, 2> eyes = {Box{n[10].x, n[12].x, n[11].y - 0.06, n[11].y + 0.2},
                                   Box{n[14].x, n[16].x, n[15].y - 0.06, n[15].y + 0.2}};
  const std::array<Box, 2> wings = {Box{-0.62, -0.36, -0.25, 0.2}, Box{0.36, 0.62, -0.25, 0.2}};
  FaceRig plain_rig = rig;
  plain_rig.options.expression_texture = false;
  const auto luma = [](const Image& im, int x, int y) {
    return 0.299 * im.at(x, y, 0) + 0.587 * im.at(x, y, 1) + 0.114 * im.at(x, y, 2);
  };
  // Shadow ink (alpha of the darkening pixels) and the rendered luma with the texture
  // over the luma without it, inside a box.
  struct Inside {
    double ink = 0, ratio = 1;
  };
  const auto inside = [&](const EmotionVector& emotion, const Box& b) {
    const SynthesizedFace s = synthesize_face(rig, *model, emotion);
    const ImageLayer layer = expression_texture_layer(face.photo, rig, s);
    const Image with = render_face(face.photo, rig, s), without = render_face(face.photo, plain_rig, s);
    Inside r;
    double lit = 0, shaded = 0;
    for (int y = 0; y < face.photo.height; ++y)
      for (int x = 0; x < face.photo.width; ++x) {
        const Vec2 p = frame.to_normalized(Vec2{x + 0.5, y + 0.5});
        if (p.x < b.x0 || p.x > b.x1 || p.y < b.y0 || p.y > b.y1) continue;
        lit += luma(without, x, y), shaded += luma(with, x, y);
        const int lx = x - layer.x, ly = y - layer.y;
        if (layer.empty() || lx < 0 || ly < 0 || lx >= layer.rgba.width || ly >= layer.rgba.height) continue;
        if (layer.rgba.at(lx, ly, 0) == 255) continue;  // highlights
        r.ink += layer.rgba.at(lx, ly, 3) / 255.0;
      }
    r.ratio = lit > 0 ? shaded / lit : 1.0;
    return r;
  };
  constexpr std::size_t happy = 0, sad = 1, angry = 2, fear = 3, surprised = 4, disgusted = 5;
  for (int side = 0; side < 2; ++side) {
    CAPTURE(side);
    const Box eye = eyes[static_cast<std::size_t>(side)], wing = wings[static_cast<std::size_t>(side)];
    // Nothing at 0, more along the slider (6 at 0.6, 280 at 0.8 here: the ramps start past
    // a small lowering and the degree curve is weak below 0.8); both ramps are full from
    // about 0.8 on, where the shade only follows the eyes' own motion (1% less at 1).
    double previous = -1;
    for (double t : {0.0, 0.6, 0.7, 0.8}) {
      CAPTURE(t);
      const double ink = inside(single(angry, t), eye).ink;
      if (t == 0.0) CHECK(ink == 0.0);
      CHECK(ink > previous);
      previous = ink;
    }
    CHECK(inside(single(angry, 1.0), eye).ink > 0.97 * previous);
    // Angry at 1: the eye and the lid above it 22-24% darker on the rendered face (the
    // photo's own tint; 15% allowed); disgust's brows come down about half as far.
    const Inside a = inside(single(angry, 1.0), eye), d = inside(single(disgusted, 1.0), eye);
    CHECK(a.ink > 200);
    CHECK(a.ratio < 0.85);
    CHECK(d.ink > 80);  // 138 here
    CHECK(d.ratio < 0.95);
    CHECK(d.ink < a.ink);
    // A smile lowers the brows a little (the London smiles' mean, 0.05 base): its lids
    // keep the old faint shade only (12 here); the raised brows of sad, fear and surprise none.
    CHECK(inside(single(happy, 1.0), eye).ink < 0.1 * a.ink);
    for (std::size_t e : {sad, fear, surprised}) CHECK(inside(single(e, 1.0), eye).ink == 0.0);
    // The nose's wings: disgust's groove (56 here, 8% darker); the smile's and fear's
    // nasolabial folds only brush the box (9 and 7), anger's none.
    const Inside w = inside(single(disgusted, 1.0), wing);
    CHECK(w.ink > 35);
    CHECK(w.ratio < 0.96);
    CHECK(inside(single(angry, 1.0), wing).ink == 0.0);
    CHECK(inside(single(happy, 1.0), wing).ink < 0.25 * w.ink);
    CHECK(inside(single(fear, 1.0), wing).ink < 0.25 * w.ink);
  }
}

TEST_CASE("expression texture: without a photo a shadow multiplies (hue kept), a highlight lightens") {
  const BundledFace face = bundled_face();
  const auto model = load_model(asset_path(kDefaultModel));
  const FaceRig rig = build_face_rig(face.points, face.photo.width, face.photo.height);
  const ImageLayer layer = draw_expression_texture(Image{}, rig, synthesize_face(rig, *model, single(2, 1.0)));
  REQUIRE_FALSE(layer.empty());
  int shadows = 0, highlights = 0, darkest = 255;
  Image skin(face.photo.width, face.photo.height, 3, 0);
  for (int y = 0; y < skin.height; ++y)
    for (int x = 0; x < skin.width; ++x) skin.at(x, y, 0) = 200, skin.at(x, y, 1) = 150, skin.at(x, y, 2) = 100;
  Image out = skin;
  composite_layer(out, layer);
  for (int y = 0; y < layer.rgba.height; ++y)
    for (int x = 0; x < layer.rgba.width; ++x) {
      const int a = layer.rgba.at(x, y, 3);
      if (a == 0) continue;
      const int r = layer.rgba.at(x, y, 0);
      CHECK((r == 0 || r == 255));
      CHECK(layer.rgba.at(x, y, 1) == r);
      CHECK(layer.rgba.at(x, y, 2) == r);
      const int px = layer.x + x, py = layer.y + y;
      if (r == 0) {
        ++shadows;
        // 200, 150, 100 times (1 - a/255), each product rounded: the ratio is the same
        // per channel within a level.
        for (int c = 0; c < 3; ++c)
          CHECK(std::abs(out.at(px, py, c) - skin.at(px, py, c) * (255 - a) / 255.0) <= 1.0);
        CHECK(a <= std::lround(0.65 * 255));  // a fold, not ink: the ratio stays >= 0.35
        darkest = std::min(darkest, static_cast<int>(out.at(px, py, 0)));
      } else {
        ++highlights;
        CHECK(a <= std::lround(0.25 * 255));
        for (int c = 0; c < 3; ++c) CHECK(out.at(px, py, c) >= skin.at(px, py, c));
      }
    }
  CHECK(shadows > 200);
  CHECK(highlights > 50);
  CHECK(darkest < 150);  // the frown's deepest line darkens the skin by over 25%
}

TEST_CASE("expression texture: on a colour photo a shadow darkens the skin as deep, red least") {
  const BundledFace face = bundled_face();
  const auto model = load_model(asset_path(kDefaultModel));
  const FaceRig rig = build_face_rig(face.points, face.photo.width, face.photo.height);
  const SynthesizedFace angry = synthesize_face(rig, *model, single(2, 1.0));
  const ImageLayer bare = draw_expression_texture(Image{}, rig, angry);
  const ImageLayer layer = expression_texture_layer(face.photo, rig, angry);
  REQUIRE_FALSE(layer.empty());
  // Rendered, against the same warp without the texture: at the photo-less layer's
  // shadow pixels the luma falls by its alpha (the tint changes the hue, not the
  // depth: within 5%, the warp resampling the photo between the source pixel the tint
  // reads and the one it lands on), and red falls least, blue most.
  FaceRig plain_rig = rig;
  plain_rig.options.expression_texture = false;
  const Image tinted = render_face(face.photo, rig, angry), plain = render_face(face.photo, plain_rig, angry);
  const auto luma = [](const Image& im, int x, int y) {
    return 0.299 * im.at(x, y, 0) + 0.587 * im.at(x, y, 1) + 0.114 * im.at(x, y, 2);
  };
  double sum_tinted = 0, sum_black = 0, sum_photo = 0;
  std::array<double, 3> channel_tinted{}, channel_plain{};
  int pixels = 0;
  for (int y = 0; y < bare.rgba.height; ++y)
    for (int x = 0; x < bare.rgba.width; ++x) {
      const int a = bare.rgba.at(x, y, 3);
      if (a < 40 || bare.rgba.at(x, y, 0) != 0) continue;
      const int px = bare.x + x, py = bare.y + y;
      ++pixels;
      sum_photo += luma(plain, px, py);
      sum_black += luma(plain, px, py) * (1 - a / 255.0);
      sum_tinted += luma(tinted, px, py);
      for (int c = 0; c < 3; ++c) {
        channel_tinted[static_cast<std::size_t>(c)] += tinted.at(px, py, c);
        channel_plain[static_cast<std::size_t>(c)] += plain.at(px, py, c);
      }
    }
  REQUIRE(pixels > 100);
  CHECK(sum_black < 0.85 * sum_photo);
  CHECK(std::abs(sum_tinted - sum_black) < 0.05 * (sum_photo - sum_black));
  const double red = channel_tinted[0] / channel_plain[0], green = channel_tinted[1] / channel_plain[1],
               blue = channel_tinted[2] / channel_plain[2];
  CHECK(red > green);
  CHECK(green > blue);
  MESSAGE("angry's fold pixels: luma " << sum_photo / pixels << " -> " << sum_tinted / pixels << " (black folds: "
          << sum_black / pixels << "); channel ratios r " << red << ", g " << green << ", b " << blue);
}

TEST_CASE("stack_layers: straight-alpha over, either layer alone when the other is empty") {
  ImageLayer below{Image(2, 1, 4, 0), 0, 0};
  below.rgba.at(0, 0, 3) = 255;  // opaque black
  below.rgba.at(1, 0, 0) = below.rgba.at(1, 0, 1) = below.rgba.at(1, 0, 2) = 255;
  below.rgba.at(1, 0, 3) = 51;  // white at 0.2
  ImageLayer above{Image(2, 1, 4, 0), 1, 0};
  above.rgba.at(0, 0, 0) = 255;  // opaque red over the white
  above.rgba.at(0, 0, 3) = 255;
  above.rgba.at(1, 0, 1) = 255;  // green at 0.5, alone at x = 2
  above.rgba.at(1, 0, 3) = 128;
  CHECK(stack_layers(below, ImageLayer{}).rgba == below.rgba);
  CHECK(stack_layers(ImageLayer{}, above).rgba == above.rgba);
  const ImageLayer s = stack_layers(below, above);
  REQUIRE(s.rgba.width == 3);
  CHECK(s.x == 0);
  CHECK(s.y == 0);
  CHECK(s.rgba.at(0, 0, 3) == 255);  // black alone
  CHECK(s.rgba.at(0, 0, 0) == 0);
  CHECK(s.rgba.at(1, 0, 0) == 255);  // red hides the white
  CHECK(s.rgba.at(1, 0, 1) == 0);
  CHECK(s.rgba.at(1, 0, 3) == 255);
  CHECK(s.rgba.at(2, 0, 1) == 255);  // green alone, its alpha kept
  CHECK(s.rgba.at(2, 0, 3) == 128);
  // Partial over partial: white 0.2 under green 0.5 is a = 0.5 + 0.2 * 0.5 = 0.6,
  // colour (green * 0.5 + white * 0.1) / 0.6.
  ImageLayer w{Image(1, 1, 4, 255), 0, 0};
  w.rgba.at(0, 0, 3) = 51;
  ImageLayer g{Image(1, 1, 4, 0), 0, 0};
  g.rgba.at(0, 0, 1) = 255;
  g.rgba.at(0, 0, 3) = 128;
  const ImageLayer wg = stack_layers(w, g);
  CHECK(wg.rgba.at(0, 0, 3) == std::lround(255 * (128 / 255.0 + 0.2 * (1 - 128 / 255.0))));
  const double a = 128 / 255.0 + 0.2 * (1 - 128 / 255.0);
  CHECK(wg.rgba.at(0, 0, 0) == std::lround(255 * 0.2 * (1 - 128 / 255.0) / a));
  CHECK(wg.rgba.at(0, 0, 1) == 255);
}
