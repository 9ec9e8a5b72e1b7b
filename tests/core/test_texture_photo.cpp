// The expression texture's use of the neutral photo (expression_texture.h,
// core/src/skin_relief.h, core/src/lid_raise.h): forehead lines only on bare skin, the
// photo's own creases deepened, and a smile's lower lids raised over the eyes.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "core/synthetic_face.h"
#include "mien/annotation.h"
#include "mien/defaults.h"
#include "mien/emotion.h"
#include "mien/expression_texture.h"
#include "mien/face_frame.h"
#include "mien/model.h"
#include "mien/paths.h"
#include "mien/synthesis.h"

using namespace mien;

namespace {

constexpr int kSize = 675;  // the London photos' size

/// A flat skin-coloured photo with a little per-pixel noise (as skin and JPEG have).
Image skin_photo() {
  Image photo(kSize, kSize, 3, 0);
  std::uint32_t state = 2463534242u;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      state ^= state << 13, state ^= state >> 17, state ^= state << 5;
      const int n = static_cast<int>(state % 5) - 2;
      photo.at(x, y, 0) = static_cast<std::uint8_t>(205 + n);
      photo.at(x, y, 1) = static_cast<std::uint8_t>(165 + n);
      photo.at(x, y, 2) = static_cast<std::uint8_t>(145 + n);
    }
  return photo;
}

/// Paints the pixels whose normalized y (neutral frame) lies in [y0, y1] with `rgb`
/// scaled by `k` (k = 1: the colour itself; k < 1: that much darker than the photo).
void paint_band(Image& photo, const FaceFrame& frame, double y0, double y1, std::array<int, 3> rgb, bool darken,
                double k = 1.0) {
  for (int y = 0; y < photo.height; ++y)
    for (int x = 0; x < photo.width; ++x) {
      const Vec2 n = frame.to_normalized(Vec2{x + 0.5, y + 0.5});
      if (n.y < y0 || n.y > y1 || std::abs(n.x) > 1.6) continue;
      for (int c = 0; c < 3; ++c)
        photo.at(x, y, c) = static_cast<std::uint8_t>(darken ? std::lround(photo.at(x, y, c) * k) : rgb[static_cast<std::size_t>(c)]);
    }
}

/// The neutral face with its brows raised by `raise` base units (AU1+2, surprise).
Shape brows_raised(const Shape& neutral, double raise) {
  const FaceFrame frame = FaceFrame::of(neutral);
  Shape s = neutral;
  for (int i = 0; i < 10; ++i) s[static_cast<std::size_t>(i)].y -= raise * frame.base;
  return s;
}

/// Shadow ink (alpha of the black pixels, in opaque pixels) of a layer whose pixels lie
/// in the neutral frame's band of normalized y in [y0, y1].
double shadow_in(const ImageLayer& layer, const FaceFrame& frame, double y0, double y1) {
  double sum = 0;
  for (int y = 0; y < layer.rgba.height; ++y)
    for (int x = 0; x < layer.rgba.width; ++x) {
      if (layer.rgba.at(x, y, 0) == 255) continue;  // highlights
      const Vec2 n = frame.to_normalized(Vec2{layer.x + x + 0.5, layer.y + y + 0.5});
      if (n.y >= y0 && n.y <= y1) sum += layer.rgba.at(x, y, 3) / 255.0;
    }
  return sum;
}

}  // namespace

TEST_CASE("expression texture: forehead lines on bare skin only, deeper where the photo already creases") {
  const Shape neutral = test::neutral_face(kSize, kSize);
  const FaceRig rig = build_face_rig(neutral, kSize, kSize);
  const FaceFrame frame = FaceFrame::of(neutral);
  const SynthesizedFace surprised = deform_face(rig, brows_raised(neutral, 0.2));
  const FoldDepths depths = measure_fold_depths(rig.neutral, surprised.points);
  for (double d : depths.forehead) CHECK(d == doctest::Approx(1.0));

  // The brows' mean height is about 1.55 here; the lines lie 0.27-1.2 above it.
  constexpr double kForeheadLow = 1.85, kForeheadHigh = 3.0;
  const Image plain = skin_photo();
  const double on_skin = shadow_in(draw_expression_texture(plain, rig, surprised), frame, kForeheadLow, kForeheadHigh);
  const double no_photo = shadow_in(draw_expression_texture(Image{}, rig, surprised), frame, kForeheadLow, kForeheadHigh);
  CHECK(on_skin > 20);
  CHECK(no_photo > 20);
  MESSAGE("forehead shadow ink: " << on_skin << " on plain skin, " << no_photo << " without a photo");

  // A fringe of dark hair over the forehead: no lines drawn on it.
  Image fringe = plain;
  paint_band(fringe, frame, kForeheadLow - 0.1, 4.0, {70, 50, 35}, false);
  const double on_hair = shadow_in(draw_expression_texture(fringe, rig, surprised), frame, kForeheadLow, kForeheadHigh);
  CHECK(on_hair < 0.1 * on_skin);

  // A lined forehead (three faint creases at rest, 1.3 px wide, 10% darker): the
  // brow raise deepens them, so more shadow than on the smooth forehead.
  Image lined = plain;
  for (double y : {2.0, 2.25, 2.5}) paint_band(lined, frame, y, y + 0.03, {}, true, 0.90);
  const double on_lines = shadow_in(draw_expression_texture(lined, rig, surprised), frame, kForeheadLow, kForeheadHigh);
  CHECK(on_lines > 1.3 * on_skin);
  MESSAGE("forehead shadow ink: " << on_hair << " under a fringe, " << on_lines << " on a lined forehead");

  // At rest nothing is drawn whatever the photo shows.
  CHECK(draw_expression_texture(lined, rig, deform_face(rig, neutral)).empty());
}

TEST_CASE("expression texture: a smile raises the lower lids over the eyes unless the FCPs already did") {
  const Annotation a = read_annotation(asset_path(kDefaultFacePoints));
  const Image photo = load_image(asset_path(kDefaultFace));
  const auto model = load_model(asset_path(kDefaultModel));
  const FaceRig rig = build_face_rig(a.points, photo.width, photo.height);
  EmotionVector happy{};
  happy[0] = 1.0;
  const SynthesizedFace face = synthesize_face(rig, *model, happy);
  const FoldDepths depths = measure_fold_depths(rig.neutral, face.points);
  REQUIRE(depths.smile > 0.9);
  CHECK(depths.eye_narrowing > 0.02);
  CHECK(depths.eye_narrowing <= 0.07);

  // The lid is drawn opaque in the photo's own colours (the folds are translucent),
  // only around the eyes: between the eye corners, from the upper lid down into the
  // cheek.
  const ImageLayer layer = expression_texture_layer(photo, rig, face);
  REQUIRE_FALSE(layer.empty());
  const FaceFrame frame = FaceFrame::of(face.points);
  const Shape n = frame.to_normalized(face.points);
  int coloured = 0, outside = 0;
  for (int y = 0; y < layer.rgba.height; ++y)
    for (int x = 0; x < layer.rgba.width; ++x) {
      if (layer.rgba.at(x, y, 3) != 255) continue;
      ++coloured;
      const Vec2 p = frame.to_normalized(Vec2{layer.x + x + 0.5, layer.y + y + 0.5});
      outside += p.x < n[10].x - 0.05 || p.x > n[16].x + 0.05 || p.y > std::max(n[11].y, n[15].y) + 0.05 ||
                 p.y < std::min(n[13].y, n[17].y) - 0.4;
    }
  CHECK(coloured > 50);
  CHECK(outside == 0);

  // The same smile with the lower lids already raised by the full lift: nothing to add.
  Shape lifted = face.points;
  for (int i : {13, 17}) lifted[static_cast<std::size_t>(i)].y -= 0.08 * FaceFrame::of(rig.neutral).base;
  CHECK(measure_fold_depths(rig.neutral, lifted).eye_narrowing == 0.0);
  // No smile, no lift.
  CHECK(measure_fold_depths(rig.neutral, rig.neutral).eye_narrowing == 0.0);
}
