// The eye interior (eye_interior.h): the eyeball under lids that open wider than in
// the neutral photo, instead of the warp's stretched iris.
//
// The iris's height is measured here independently of the layer's own iris finder: the
// neutral eye's centre column is the middle of the dark run along the eye's middle row
// (luma below half-way between the row's darkest and its 85th-percentile "sclera"
// level), and an image's iris height in that column is the sum, over the rows between
// that image's upper and lower lid FCPs, of each row's darkness between the sclera
// level (0) and the darkest level (1), clamped. Sums are robust to the half-pixel
// shifts of a moved edge that a count of dark rows would turn into whole rows.

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <string>

#include "mien/emotion.h"
#include "mien/eye_interior.h"
#include "mien/face_frame.h"
#include "mien/face_set.h"
#include "mien/model.h"
#include "mien/synthesis.h"
#include "test_common.h"

using namespace mien;

namespace {

EmotionVector emotion_of(std::initializer_list<std::pair<const char*, double>> parts) {
  EmotionVector v{};
  for (const auto& [name, t] : parts) v[static_cast<std::size_t>(emotion_index(name))] = t;
  return v;
}

double eye_test_luma(const Image& image, int x, int y) {
  if (image.channels < 3) return image.at(x, y, 0);
  return 0.299 * image.at(x, y, 0) + 0.587 * image.at(x, y, 1) + 0.114 * image.at(x, y, 2);
}

/// Mean luma of the 3 pixels x-1..x+1 on row y.
double luma3(const Image& image, int x, int y) {
  return (eye_test_luma(image, x - 1, y) + eye_test_luma(image, x, y) + eye_test_luma(image, x + 1, y)) / 3.0;
}

/// The neutral eye's iris column and its iris and sclera levels.
struct IrisColumn {
  int x = 0;
  double iris = 0, sclera = 0;
  double width = 0;  ///< the iris's run along the eye's middle row darker than threshold(), pixels
  double threshold() const { return 0.5 * (iris + sclera); }
};

IrisColumn iris_column(const Image& photo, const Shape& p, int eye) {
  const EyeLandmarks& m = kEyeLandmarks[static_cast<std::size_t>(eye)];
  const double x0 = std::min(p[m.outer].x, p[m.inner].x), x1 = std::max(p[m.outer].x, p[m.inner].x);
  const int y = static_cast<int>(0.5 * (p[m.top].y + p[m.bottom].y));
  std::vector<double> row;
  const int from = static_cast<int>(x0 + 0.1 * (x1 - x0)), to = static_cast<int>(x1 - 0.1 * (x1 - x0));
  for (int x = from; x <= to; ++x)
    row.push_back((eye_test_luma(photo, x, y - 1) + eye_test_luma(photo, x, y) + eye_test_luma(photo, x, y + 1)) / 3.0);
  std::vector<double> sorted = row;
  std::sort(sorted.begin(), sorted.end());
  IrisColumn c;
  c.sclera = sorted[sorted.size() * 85 / 100];
  const double half = 0.5 * (sorted.front() + c.sclera);
  // The longest run below half-way (the catchlight may split it: bridge 2 px gaps).
  int best_a = 0, best_b = -1;
  for (int a = 0; a < static_cast<int>(row.size());) {
    if (row[static_cast<std::size_t>(a)] >= half) { ++a; continue; }
    int b = a, gap = 0;
    for (int k = a + 1; k < static_cast<int>(row.size()) && gap <= 2; ++k) {
      if (row[static_cast<std::size_t>(k)] < half) b = k, gap = 0;
      else ++gap;
    }
    if (b - a > best_b - best_a) best_a = a, best_b = b;
    a = b + 1;
  }
  c.x = from + (best_a + best_b) / 2;
  std::vector<double> iris(row.begin() + best_a, row.begin() + best_b + 1);
  std::sort(iris.begin(), iris.end());
  c.iris = iris[iris.size() / 2];
  // The width at the threshold the height is measured with (iris to sclera half-way),
  // so that a circle measures as wide as tall.
  int a = c.x - from, b = a;
  const auto dark = [&](int i) { return i >= 0 && i < static_cast<int>(row.size()) && row[static_cast<std::size_t>(i)] < c.threshold(); };
  const auto bridged = [&](int i, int step) { return dark(i) || dark(i + step) || dark(i + 2 * step); };
  while (a > 0 && bridged(a - 1, -1)) --a;
  while (b + 1 < static_cast<int>(row.size()) && bridged(b + 1, 1)) ++b;
  while (!dark(a) && a < b) ++a;
  while (!dark(b) && b > a) --b;
  c.width = b - a + 1;
  return c;
}

/// The iris's height in column c.x of `image`: the run of rows darker than half-way
/// between iris and sclera around the darkest row (bridging a catchlight of up to 2
/// rows), between `points`' lower lid FCP and 0.04 base under its upper lid FCP (under
/// the lash line and the lid's shadow, which are dark too).
double iris_height(const Image& image, const Shape& points, int eye, const IrisColumn& c) {
  const EyeLandmarks& m = kEyeLandmarks[static_cast<std::size_t>(eye)];
  const double base = FaceFrame::of(points).base;
  const int y0 = static_cast<int>(std::ceil(points[m.top].y + 0.04 * base)), y1 = static_cast<int>(points[m.bottom].y);
  if (y1 <= y0) return 0;
  int darkest = y0;
  for (int y = y0; y <= y1; ++y)
    if (luma3(image, c.x, y) < luma3(image, c.x, darkest)) darkest = y;
  const auto extend = [&](int step) {
    int end = darkest, gap = 0;
    for (int y = darkest + step; y >= y0 && y <= y1 && gap <= 2; y += step) {
      if (luma3(image, c.x, y) < c.threshold()) end = y, gap = 0;
      else ++gap;
    }
    return end;
  };
  return extend(1) - extend(-1) + 1;
}

/// Mean absolute luma difference between `image` and the neutral photo in column c.x,
/// over the neutral eyeball's rows (0.08 base under the neutral upper lid FCP, clear of
/// the lid's shadow band the layer replaces, to 0.02 base over the lower one): the
/// unstretched eyeball shows there as it was.
double eyeball_difference(const Image& image, const Image& neutral_photo, const Shape& neutral, int eye,
                          const IrisColumn& c) {
  const EyeLandmarks& m = kEyeLandmarks[static_cast<std::size_t>(eye)];
  const double base = FaceFrame::of(neutral).base;
  const int y0 = static_cast<int>(std::ceil(neutral[m.top].y + 0.08 * base));
  const int y1 = static_cast<int>(neutral[m.bottom].y - 0.02 * base);
  double sum = 0;
  int n = 0;
  for (int y = y0; y <= y1; ++y, ++n) sum += std::abs(luma3(image, c.x, y) - luma3(neutral_photo, c.x, y));
  return n ? sum / n : 0.0;
}

/// Every sixth London subject: 12 faces of different sexes, eye colours and sizes.
std::vector<const FaceRecord*> some_london_faces(const FaceSet& set) {
  std::vector<const FaceRecord*> out;
  const std::vector<FacePair> pairs = set.pairs("dlib");
  for (std::size_t i = 0; i < pairs.size(); i += 6) out.push_back(pairs[i].neutral);
  return out;
}

Image upscale2(const Image& image) {
  Image out(2 * image.width, 2 * image.height, image.channels);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < image.channels; ++c) out.at(x, y, c) = image.at(x / 2, y / 2, c);
  return out;
}

}  // namespace

TEST_CASE("eye interior: widened eyes keep a round iris of neutral size on London faces, both warps, any size") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const FaceSet set = FaceSet::load(*data / "london");
  const auto model = load_model(test::assets() / "models" / "additive.json");
  struct Case {
    const char* name;
    EmotionVector emotion;
  };
  const Case cases[] = {{"surprised=1", emotion_of({{"surprised", 1.0}})},
                        {"fear=1,surprised=1", emotion_of({{"fear", 1.0}, {"surprised", 1.0}})}};
  // With the layer the iris is the neutral one, uncovered: at least as tall as it showed
  // in the photo and at most as tall as it is wide (a circle: the raised lid uncovers the
  // top a neutral lid hides, up to 8 px here), give or take 2.5 px (a limbus fades over
  // about 2 px, so a threshold across it and one down it can disagree by that); below
  // the neutral lid line the eyeball is the photo's, within 8 levels on average (the
  // corners move a little with the face; JPEG noise). Without it the warp stretches it:
  // far from the photo's eyeball.
  constexpr double kSlackPx = 2.5, kSameEyeball = 8.0;
  for (const WarpMode mode : {WarpMode::triangles, WarpMode::smooth})
    for (const Case& c : cases) {
      CAPTURE(warp_mode_name(mode));
      CAPTURE(std::string(c.name));
      SynthesisOptions options;
      options.warp = mode;
      double sum_neutral = 0, sum_width = 0, sum_with = 0, sum_without = 0, diff_with = 0, diff_without = 0;
      int eyes = 0, moved_without = 0;
      for (const FaceRecord* record : some_london_faces(set)) {
        const Image photo = load_image(set.image_path(*record));
        const FaceRig rig = build_face_rig(record->points, photo.width, photo.height, options);
        FaceRig plain = rig;
        plain.options.eye_interior = false;
        const SynthesizedFace face = synthesize_face(rig, *model, c.emotion);
        const Image with = render_face(photo, rig, face), without = render_face(photo, plain, face);
        for (int e = 0; e < 2; ++e) {
          CAPTURE(record->subject);
          CAPTURE(e);
          const IrisColumn column = iris_column(photo, rig.neutral, e);
          const double neutral = iris_height(photo, rig.neutral, e, column);
          const double h_with = iris_height(with, face.points, e, column);
          const double h_without = iris_height(without, face.points, e, column);
          const double d_with = eyeball_difference(with, photo, rig.neutral, e, column);
          const double d_without = eyeball_difference(without, photo, rig.neutral, e, column);
          INFO("iris height: neutral " << neutral << " px (width " << column.width << "), with the layer " << h_with
                                       << ", without " << h_without << "; eyeball difference " << d_with << " levels with, "
                                       << d_without << " without");
          CHECK(h_with >= neutral - kSlackPx);
          CHECK(h_with <= column.width + kSlackPx);
          CHECK(d_with <= kSameEyeball);
          ++eyes;
          moved_without += d_without > kSameEyeball;
          sum_neutral += neutral, sum_width += column.width, sum_with += h_with, sum_without += h_without;
          diff_with += d_with, diff_without += d_without;
        }
      }
      MESSAGE(std::setprecision(3) << warp_mode_name(mode) << ", " << std::string(c.name) << ", " << eyes << " eyes: iris height neutral "
                                   << sum_neutral / eyes << " px (width " << sum_width / eyes << "), with the layer "
                                   << sum_with / eyes << ", without " << sum_without / eyes
                                   << "; eyeball difference from the photo " << diff_with / eyes << " levels with, "
                                   << diff_without / eyes << " without (over " << kSameEyeball << " on " << moved_without
                                   << " eyes)");
      // Without the layer the warp stretches the eyeball (so the checks above can fail).
      CHECK(moved_without >= eyes * 3 / 4);
    }

  // A photo twice the size (points scaled with it) gives the same proportions.
  const FaceRecord* record = set.find("002", "neutral", "dlib");
  REQUIRE(record);
  const Image photo = upscale2(load_image(set.image_path(*record)));
  Shape big = record->points;
  for (Vec2& p : big) p *= 2.0;
  const FaceRig rig = build_face_rig(big, photo.width, photo.height);
  const SynthesizedFace face = synthesize_face(rig, *model, cases[1].emotion);
  FaceRig plain = rig;
  plain.options.eye_interior = false;
  const Image with = render_face(photo, rig, face), without = render_face(photo, plain, face);
  for (int e = 0; e < 2; ++e) {
    CAPTURE(e);
    const IrisColumn column = iris_column(photo, rig.neutral, e);
    const double neutral = iris_height(photo, rig.neutral, e, column);
    const double h_with = iris_height(with, face.points, e, column);
    INFO("at twice the size: neutral " << neutral << " px (width " << column.width << "), with the layer " << h_with);
    CHECK(h_with >= neutral - 2 * kSlackPx);  // twice the pixels: twice the edge's blur
    CHECK(h_with <= column.width + 2 * kSlackPx);
    CHECK(eyeball_difference(with, photo, rig.neutral, e, column) <= kSameEyeball);
    CHECK(eyeball_difference(without, photo, rig.neutral, e, column) > kSameEyeball);
  }
}

TEST_CASE("eye interior: white sclera, in the photo's own colour, shows above the iris of a widened eye") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const FaceSet set = FaceSet::load(*data / "london");
  const auto model = load_model(test::assets() / "models" / "additive.json");
  const EmotionVector fear_surprise = emotion_of({{"fear", 1.0}, {"surprised", 1.0}});
  int eyes = 0, white_with = 0, rows_with = 0, rows_without = 0;
  for (const FaceRecord* record : some_london_faces(set)) {
    const Image photo = load_image(set.image_path(*record));
    const FaceRig rig = build_face_rig(record->points, photo.width, photo.height);
    FaceRig plain = rig;
    plain.options.eye_interior = false;
    const SynthesizedFace face = synthesize_face(rig, *model, fear_surprise);
    const Image with = render_face(photo, rig, face), without = render_face(photo, plain, face);
    for (int e = 0; e < 2; ++e) {
      CAPTURE(record->subject);
      CAPTURE(e);
      const EyeLandmarks& m = kEyeLandmarks[static_cast<std::size_t>(e)];
      const IrisColumn column = iris_column(photo, rig.neutral, e);
      // In the iris's column, from just under the raised lid FCP down to the neutral lid
      // FCP (where the neutral iris's visible top was): the band the lid uncovered. Rows
      // count as white at 0.75 of the photo's sclera level, each the mean of 5 columns
      // (a catchlight, which the stretched iris carries up into the band, is narrower).
      const auto white_rows = [&](const Image& image, double* brightest) {
        int rows = 0;
        for (int y = static_cast<int>(face.points[m.top].y) + 1; y <= static_cast<int>(rig.neutral[m.top].y); ++y) {
          const double l = (luma3(image, column.x - 1, y) + luma3(image, column.x + 1, y)) / 2;
          rows += l >= 0.75 * column.sclera;
          *brightest = std::max(*brightest, l);
        }
        return rows;
      };
      double b_with = 0, b_without = 0;
      const int r_with = white_rows(with, &b_with), r_without = white_rows(without, &b_without);
      INFO("sclera " << column.sclera << ": white rows in the new band " << r_with << " (brightest " << b_with
                     << "), without the layer " << r_without << " (" << b_without << ")");
      ++eyes;
      white_with += r_with >= 2;
      rows_with += r_with, rows_without += r_without;
      // No whiter than the photo's own sclera (this row's estimate of it runs low on
      // shadowed eyes, where the layer's own, from the whole eye, is up to 30% brighter).
      CHECK(b_with <= 1.3 * column.sclera + 5);
    }
  }
  MESSAGE("fear=1,surprised=1: at least 2 white rows above the iris in " << white_with << " of " << eyes
                                                                      << " eyes; white rows per eye " << double(rows_with) / eyes
                                                                      << " with the layer, " << double(rows_without) / eyes << " without");
  // The iris column of this test's own finder misses the iris on a few eyes (a lid's
  // shadow darker than a light iris), and a large iris keeps its top close under the
  // raised lid: most eyes, not all, show a white band in that column.
  CHECK(white_with >= eyes * 5 / 6);
  CHECK(rows_with >= 3 * rows_without);
}

TEST_CASE("eye interior: nothing is drawn for eyes that keep or narrow their opening") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const FaceSet set = FaceSet::load(*data / "london");
  const auto model = load_model(test::assets() / "models" / "additive.json");
  const std::pair<const char*, EmotionVector> cases[] = {{"neutral", EmotionVector{}},
                                                        {"happy=1", emotion_of({{"happy", 1.0}})},
                                                        {"angry=1", emotion_of({{"angry", 1.0}})},
                                                        {"disgusted=1", emotion_of({{"disgusted", 1.0}})}};
  const std::vector<FacePair> pairs = set.pairs("dlib");
  REQUIRE(pairs.size() == 69);
  for (const auto& named_case : cases) {  // no structured binding: clang 14 cannot capture one (CAPTURE)
    const char* name = named_case.first;
    const EmotionVector& emotion = named_case.second;
    int empty = 0;
    for (const FacePair& pair : pairs) {
      const FaceRig rig = build_face_rig(pair.neutral->points, 675, 675);
      const SynthesizedFace face = synthesize_face(rig, *model, emotion);
      const auto growth = eye_opening_growth(rig.neutral, face.points);
      CAPTURE(pair.neutral->subject);
      CHECK(growth[0] <= 0.0);
      CHECK(growth[1] <= 0.0);
      // A photo of the rig's size; its content does not matter when nothing is drawn.
      empty += eye_interior_layer(Image(675, 675, 3, 128), rig, face).empty();
    }
    CAPTURE(name);
    CHECK(empty == 69);
  }
}

TEST_CASE("eye interior: the layer fades in along the slider, with no pop where the eye starts to widen") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const FaceSet set = FaceSet::load(*data / "london");
  const auto model = load_model(test::assets() / "models" / "additive.json");
  for (const char* subject : {"002", "101"}) {
    CAPTURE(subject);
    const FaceRecord* record = set.find(subject, "neutral", "dlib");
    REQUIRE(record);
    const Image photo = load_image(set.image_path(*record));
    const FaceRig rig = build_face_rig(record->points, photo.width, photo.height);
    FaceRig plain = rig;
    plain.options.eye_interior = false;
    const auto widest = [&](double t) {
      const auto g = eye_opening_growth(rig.neutral, synthesize_face(rig, *model, emotion_of({{"surprised", t}})).points);
      return std::max(g[0], g[1]);
    };
    // The slider value where an eye first opens wider than neutral, by bisection.
    double lo = 0.0, hi = 1.0;
    REQUIRE(widest(hi) > kEyeGrowthRamp);
    while (hi - lo > 1e-5) (widest(0.5 * (lo + hi)) > 0 ? hi : lo) = 0.5 * (lo + hi);
    CHECK(eye_interior_layer(photo, rig, synthesize_face(rig, *model, emotion_of({{"surprised", lo}}))).empty());
    // Just past it the layer is faint: a twentieth of the fade-in ramp of growth in, the
    // render differs from the warp alone by at most the fade's share of full contrast
    // (smoothstep(0.05) = 0.7%: 2 levels) plus a level of rounding.
    double t = hi;
    while (widest(t) < 0.05 * kEyeGrowthRamp) t += 1e-4;
    const SynthesizedFace just = synthesize_face(rig, *model, emotion_of({{"surprised", t}}));
    const ImageLayer layer = eye_interior_layer(photo, rig, just);
    REQUIRE_FALSE(layer.empty());
    const Image with = render_face(photo, rig, just), without = render_face(photo, plain, just);
    int largest = 0;
    for (std::size_t i = 0; i < with.pixels.size(); ++i) largest = std::max(largest, std::abs(int(with.pixels[i]) - int(without.pixels[i])));
    const double fade = widest(t) / kEyeGrowthRamp;
    CHECK(largest <= 255.0 * fade * fade * (3 - 2 * fade) + 1.0);
    // Along the slider the layer's coverage (sum of alpha) only grows.
    double last = 0;
    for (int step = 0; step <= 20; ++step) {
      const ImageLayer l = eye_interior_layer(photo, rig, synthesize_face(rig, *model, emotion_of({{"surprised", step / 20.0}})));
      double sum = 0;
      for (int y = 0; y < l.rgba.height; ++y)
        for (int x = 0; x < l.rgba.width; ++x) sum += l.rgba.at(x, y, 3) / 255.0;
      CAPTURE(step);
      CHECK(sum >= 0.98 * last);
      last = std::max(last, sum);
    }
    CHECK(last > 100);  // at surprised=1 both apertures hold well over 100 px
  }
}

TEST_CASE("eye interior: pixels outside the widened eyes are untouched") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const FaceSet set = FaceSet::load(*data / "london");
  const auto model = load_model(test::assets() / "models" / "additive.json");
  for (const WarpMode mode : {WarpMode::triangles, WarpMode::smooth})
    for (const char* subject : {"013", "066", "112"}) {
      CAPTURE(warp_mode_name(mode));
      CAPTURE(subject);
      const FaceRecord* record = set.find(subject, "neutral", "dlib");
      REQUIRE(record);
      const Image photo = load_image(set.image_path(*record));
      SynthesisOptions options;
      options.warp = mode;
      const FaceRig rig = build_face_rig(record->points, photo.width, photo.height, options);
      FaceRig plain = rig;
      plain.options.eye_interior = false;
      const SynthesizedFace face = synthesize_face(rig, *model, emotion_of({{"fear", 1.0}, {"surprised", 1.0}}));
      const Image with = render_face(photo, rig, face), without = render_face(photo, plain, face);
      const double base = FaceFrame::of(rig.neutral).base;
      // Each eye's box: its corners across, from a little above its raised lid FCP to
      // a little below its lower lid FCP.
      const auto in_an_eye = [&](int x, int y) {
        for (const EyeLandmarks& m : kEyeLandmarks) {
          const Shape& p = face.points;
          const double x0 = std::min(p[m.outer].x, p[m.inner].x) - 1, x1 = std::max(p[m.outer].x, p[m.inner].x) + 1;
          const double y0 = p[m.top].y - 0.05 * base, y1 = p[m.bottom].y + 0.02 * base + 1;
          if (x + 0.5 >= x0 && x + 0.5 <= x1 && y + 0.5 >= y0 && y + 0.5 <= y1) return true;
        }
        return false;
      };
      int changed = 0, outside = 0;
      for (int y = 0; y < with.height; ++y)
        for (int x = 0; x < with.width; ++x)
          for (int c = 0; c < with.channels; ++c)
            if (with.at(x, y, c) != without.at(x, y, c)) {
              ++changed;
              outside += !in_an_eye(x, y);
              break;
            }
      CHECK(changed > 200);
      CHECK(outside == 0);
    }
}

TEST_CASE("eye interior: grey photos, other sizes and schemas, and the switch") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const FaceSet set = FaceSet::load(*data / "london");
  const auto model = load_model(test::assets() / "models" / "additive.json");
  const FaceRecord* record = set.find("045", "neutral", "dlib");
  REQUIRE(record);
  const Image colour = load_image(set.image_path(*record));
  const Image grey = convert_channels(colour, 1);
  const FaceRig rig = build_face_rig(record->points, colour.width, colour.height);
  const SynthesizedFace face = synthesize_face(rig, *model, emotion_of({{"surprised", 1.0}}));
  const ImageLayer layer = eye_interior_layer(grey, rig, face);
  REQUIRE_FALSE(layer.empty());
  int opaque = 0;
  for (int y = 0; y < layer.rgba.height; ++y)
    for (int x = 0; x < layer.rgba.width; ++x) {
      if (layer.rgba.at(x, y, 3) == 0) continue;
      ++opaque;
      CHECK(layer.rgba.at(x, y, 0) == layer.rgba.at(x, y, 1));
      CHECK(layer.rgba.at(x, y, 1) == layer.rgba.at(x, y, 2));
    }
  CHECK(opaque > 100);
  // A photo that is not the rig's size, or none, draws nothing (as the mouth interior).
  CHECK(eye_interior_layer(Image(100, 100, 3, 0), rig, face).empty());
  CHECK(eye_interior_layer(Image(), rig, face).empty());
  FaceRig off = rig;
  off.options.eye_interior = false;
  CHECK(eye_interior_layer(colour, off, face).empty());
  // overlay_layer stacks it: the overlay differs from the one without it.
  const ImageLayer on_overlay = overlay_layer(colour, rig, face), off_overlay = overlay_layer(colour, off, face);
  CHECK_FALSE((on_overlay.rgba == off_overlay.rgba && on_overlay.x == off_overlay.x && on_overlay.y == off_overlay.y));
  // A shape that is not FCP30 has no eyes to open (the triangle warp takes any shape;
  // the smooth warp refuses it).
  const Shape three = {{10, 10}, {50, 10}, {30, 40}};
  const FaceRig small = build_face_rig(three, 64, 64, {WarpMode::triangles});
  CHECK(draw_eye_interior(Image(64, 64, 3, 0), small, deform_face(small, {{10, 10}, {50, 10}, {30, 20}})).empty());
}
