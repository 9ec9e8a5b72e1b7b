// The mouth interior (mouth_interior.h): what shows between lips that part
// further than in the neutral photo.
//
// "Keeps the lips' colour" (the issue's measure) is defined per face from the neutral
// photo itself: the lips are the pixels whose centres lie between the outer and the
// inner lip lines; their mean colour is m and d50 is the median of their RGB distances
// to m. A pixel keeps the lips' colour when its distance to m is at most d50, i.e. it
// is as close to the lips' mean as half of the real lip pixels are.
// Calibrated per face because lips differ in colour and texture spread from face to
// face (a fixed threshold would be lenient on some and impossible on others); the
// stretched lip band the layer replaces scores like the lips themselves (measured below).

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>

#include "core/synthetic_face.h"
#include "mien/annotation.h"
#include "mien/defaults.h"
#include "mien/face_set.h"
#include "mien/model.h"
#include "mien/mouth_interior.h"
#include "mien/paths.h"
#include "mien/schema.h"
#include "mien/synthesis.h"
#include "test_common.h"

using namespace mien;

namespace {

using mien::test::fcp;

bool inside(const std::vector<Vec2>& polygon, Vec2 p) {
  bool in = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vec2 a = polygon[i], b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

/// Pixels whose centres are inside the polygon.
template <class Visit>
void pixels_inside(const std::vector<Vec2>& polygon, int width, int height, Visit&& visit) {
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (Vec2 p : polygon) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  for (int y = std::max(0, int(y0) - 1); y <= std::min(height - 1, int(y1) + 1); ++y)
    for (int x = std::max(0, int(x0) - 1); x <= std::min(width - 1, int(x1) + 1); ++x)
      if (inside(polygon, {x + 0.5, y + 0.5})) visit(x, y);
}

std::array<double, 3> rgb(const Image& image, int x, int y) {
  if (image.channels < 3) return {double(image.at(x, y, 0)), double(image.at(x, y, 0)), double(image.at(x, y, 0))};
  return {double(image.at(x, y, 0)), double(image.at(x, y, 1)), double(image.at(x, y, 2))};
}

double colour_distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/// The neutral lips' mean colour and the median distance of their pixels to it.
struct LipColour {
  std::array<double, 3> mean{};
  double d50 = 0;
};

LipColour lip_colour(const Image& photo, const Shape& p) {
  const std::vector<Vec2> upper = {p[18], p[19], p[20], p[21], p[22], p[28], p[27], p[26]};
  const std::vector<Vec2> lower = {p[22], p[23], p[24], p[25], p[18], p[26], p[29], p[28]};
  std::vector<std::array<double, 3>> pixels;
  for (const auto* lip : {&upper, &lower})
    pixels_inside(*lip, photo.width, photo.height, [&](int x, int y) { pixels.push_back(rgb(photo, x, y)); });
  LipColour c;
  REQUIRE(!pixels.empty());
  for (const auto& q : pixels)
    for (int k = 0; k < 3; ++k) c.mean[k] += q[k] / static_cast<double>(pixels.size());
  std::vector<double> d;
  for (const auto& q : pixels) d.push_back(colour_distance(q, c.mean));
  std::sort(d.begin(), d.end());
  c.d50 = d[d.size() / 2];
  return c;
}

/// Share of the synthesized opening's pixels (centres inside the inner-lip polygon)
/// that keep the lips' colour in `rendered`; `count` gets the number of such pixels.
double share_in_lip_colour(const Image& rendered, const FaceRig& rig, const SynthesizedFace& face,
                           const LipColour& lips, std::size_t* count = nullptr) {
  std::size_t n = 0, lip = 0;
  pixels_inside(inner_lip_opening(rig, face.points).polygon(), rendered.width, rendered.height, [&](int x, int y) {
    ++n;
    lip += colour_distance(rgb(rendered, x, y), lips.mean) <= lips.d50;
  });
  if (count) *count = n;
  return n ? static_cast<double>(lip) / static_cast<double>(n) : 0.0;
}

/// How far the opening grew from the neutral one, at its middle (pixels).
double parting_growth(const Shape& neutral, const Shape& points) {
  return (points[29].y - points[27].y) - (neutral[29].y - neutral[27].y);
}

double luma(const Image& image, int x, int y) {
  const auto c = rgb(image, x, y);
  return 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2];
}

/// The y of a left-to-right chain at x (linear between its points; clamped at the ends).
double chain_y(const std::vector<Vec2>& chain, double x) {
  if (x <= chain.front().x) return chain.front().y;
  for (std::size_t i = 1; i < chain.size(); ++i)
    if (x <= chain[i].x) {
      const double f = (x - chain[i - 1].x) / std::max(1e-9, chain[i].x - chain[i - 1].x);
      return chain[i - 1].y + f * (chain[i].y - chain[i - 1].y);
    }
  return chain.back().y;
}

/// Height (rows) of the teeth in column x between rows y0 and y1: each row counts by its
/// luma between `dark` (0) and `bright` (1), clamped, so a row half-way counts a half.
/// Sums are robust to the half-pixel shifts of a moved band that a count of bright rows
/// would turn into whole rows.
double teeth_rows(const Image& image, int x, int y0, int y1, double dark, double bright) {
  double rows = 0;
  for (int y = y0; y <= y1; ++y) rows += std::clamp((luma(image, x, y) - dark) / (bright - dark), 0.0, 1.0);
  return rows;
}

}  // namespace

TEST_CASE("mouth interior: the opening runs through the schema's inner lip points, bowed") {
  const Shape neutral = test::open_jaw(test::neutral_face(400, 400), 0.2);
  const FaceRig rig = build_face_rig(neutral, 400, 400, {WarpMode::triangles, true, true});  // its own chains
  const LipOpening o = inner_lip_opening(rig, neutral);
  REQUIRE(o.upper.size() == 13);
  REQUIRE(o.lower.size() == 13);
  CHECK(o.upper.front() == neutral[fcp("lip.inner.L")]);
  CHECK(o.upper[6] == neutral[fcp("lip.inner.upper")]);
  CHECK(o.upper.back() == neutral[fcp("lip.inner.R")]);
  CHECK(o.lower[6] == neutral[fcp("lip.inner.lower")]);
  CHECK(o.lower.front() == o.upper.front());
  CHECK(o.lower.back() == o.upper.back());
  const std::vector<Vec2> polygon = o.polygon();
  REQUIRE(polygon.size() == 24);  // 13 upper, then the lower's 11 inner points back
  CHECK(polygon[12 + 6] == neutral[fcp("lip.inner.lower")]);
  // Bowed outward: halfway between the left end and the middle, the lower edge lies
  // below its chord and the upper edge above its chord (the mouth opened: a lens).
  const Vec2 lower_chord = 0.5 * (neutral[fcp("lip.inner.L")] + neutral[fcp("lip.inner.lower")]);
  const Vec2 upper_chord = 0.5 * (neutral[fcp("lip.inner.L")] + neutral[fcp("lip.inner.upper")]);
  CHECK(o.lower[3].y > lower_chord.y + 1.0);
  CHECK(o.upper[3].y < upper_chord.y);
  // A closed mouth's opening has no area: both edges coincide.
  const Shape closed = test::neutral_face(400, 400);
  const LipOpening c = inner_lip_opening(rig, closed);
  for (std::size_t i = 0; i < c.upper.size(); ++i) CHECK(glm::distance(c.upper[i], c.lower[i]) < 0.5);
}

namespace {

/// The opening's area over its bounding box along the inner lip chord: 0.5 for the
/// chords' diamond, 0.6 for the lens, pi/4 = 0.785 for an ellipse.
double opening_fullness(const LipOpening& o) {
  const std::vector<Vec2> p = o.polygon();
  double twice_area = 0;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) twice_area += p[j].x * p[i].y - p[i].x * p[j].y;
  const Vec2 left = o.upper.front(), right = o.upper.back();
  const Vec2 along = glm::normalize(right - left), across{-along.y, along.x};
  const double height = std::abs(glm::dot(o.upper[6] - o.lower[6], across));
  return std::abs(twice_area) / 2 / (glm::distance(left, right) * height);
}

}  // namespace

TEST_CASE("mouth interior: lips that part a little open a lens, a dropped jaw an oval") {
  const Shape neutral = test::neutral_face(400, 400);
  const FaceRig rig = build_face_rig(neutral, 400, 400, {WarpMode::triangles, true, true});
  const auto aspect = [&](const LipOpening& o) {
    return glm::distance(o.upper[6], o.lower[6]) / glm::distance(o.upper.front(), o.upper.back());
  };
  // A slit (aspect under 0.15): the lens, 0.6 of its box, pointed at the corners.
  const LipOpening slit = inner_lip_opening(rig, test::open_jaw(neutral, 0.05));
  REQUIRE(aspect(slit) < 0.15);
  CHECK(opening_fullness(slit) == doctest::Approx(0.6).epsilon(0.03));
  // A dropped jaw (aspect over 0.5): the quarter ellipses, pi/4 of the box less what the
  // 24-sided polygon cuts off (0.776 for a regular one).
  const LipOpening wide = inner_lip_opening(rig, test::open_jaw(neutral, 0.4));
  REQUIRE(aspect(wide) > 0.5);
  CHECK(opening_fullness(wide) == doctest::Approx(0.776).epsilon(0.02));
  // Level where it crosses the midline: the points either side of the lower lip's middle
  // lie within 8% of the middle's offset from the chord of it (the lens puts them 6.8%
  // back towards the chord, the oval 3.4%, the diamond's peak 1/6).
  for (const LipOpening* o : {&slit, &wide}) {
    const double middle_offset = glm::distance(o->lower[6], 0.5 * (o->lower.front() + o->lower.back()));
    CHECK(std::abs(o->lower[5].y - o->lower[6].y) < 0.08 * middle_offset);
    CHECK(std::abs(o->lower[7].y - o->lower[6].y) < 0.08 * middle_offset);
  }
  // Between the two the fullness grows with the opening, without a jump.
  double last = opening_fullness(slit);
  for (double f = 0.075; f <= 0.4001; f += 0.025) {
    const double full = opening_fullness(inner_lip_opening(rig, test::open_jaw(neutral, f)));
    CHECK(full >= last - 1e-9);
    CHECK(full - last < 0.05);
    last = full;
  }
}

TEST_CASE("mouth interior: nothing is drawn unless the lips part further than in the photo") {
  const Image photo = test::test_picture(400, 400, 3);
  const Shape neutral = test::neutral_face(400, 400);
  const FaceRig rig = build_face_rig(neutral, 400, 400);
  CHECK(mouth_interior_layer(photo, rig, deform_face(rig, neutral)).empty());
  // From the rig's neutral (its touching inner lips are one point, mesh_landmarks).
  Shape moved = rig.neutral;  // the whole mouth moves 4 px down and 2 px right: no new gap
  for (int i = 18; i < 30; ++i) moved[i] += Vec2{2, 4};
  CHECK(mouth_interior_layer(photo, rig, deform_face(rig, moved)).empty());
  Shape barely = rig.neutral;  // parted by less than a pixel
  barely[fcp("lip.inner.lower")].y += 0.9;
  CHECK(mouth_interior_layer(photo, rig, deform_face(rig, barely)).empty());
  const SynthesizedFace open = deform_face(rig, test::open_jaw(neutral, 0.2));
  CHECK_FALSE(mouth_interior_layer(photo, rig, open).empty());
  FaceRig off = rig;
  off.options.mouth_interior = false;
  CHECK(mouth_interior_layer(photo, off, open).empty());
}

TEST_CASE("mouth interior: the layer covers exactly the opening, with a 1 px feathered edge") {
  const Image photo = test::test_picture(800, 800, 3);
  const Shape neutral = test::neutral_face(800, 800);
  const FaceRig rig = build_face_rig(neutral, 800, 800);
  const SynthesizedFace face = deform_face(rig, test::open_jaw(neutral, 0.3));
  const ImageLayer layer = mouth_interior_layer(photo, rig, face);
  REQUIRE_FALSE(layer.empty());
  REQUIRE(layer.rgba.channels == 4);
  const std::vector<Vec2> polygon = inner_lip_opening(rig, face.points).polygon();
  // Distance of a point to the outline, signed (positive inside).
  auto signed_distance = [&](Vec2 p) {
    double d = 1e9;
    for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
      const Vec2 a = polygon[j], b = polygon[i];
      const double t = std::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
      d = std::min(d, glm::distance(p, a + t * (b - a)));
    }
    return inside(polygon, p) ? d : -d;
  };
  std::size_t opaque = 0, clear = 0, wrong = 0;
  for (int y = 0; y < layer.rgba.height; ++y)
    for (int x = 0; x < layer.rgba.width; ++x) {
      const double d = signed_distance({layer.x + x + 0.5, layer.y + y + 0.5});
      const int a = layer.rgba.at(x, y, 3);
      // Beyond a pixel from the outline the alpha is all or nothing; the vertical-gap
      // distance the layer uses is exact on the straight edges away from the ends.
      if (d > 1.0) { opaque += a == 255; wrong += a != 255; }
      if (d < -1.0) { clear += a == 0; wrong += a != 0; }
    }
  CHECK(wrong == 0);
  CHECK(opaque > 800);  // measured: 994 at 800 x 800
  CHECK(clear > 100);
  // The layer's box holds the whole opening, and lies in the image.
  for (Vec2 p : polygon) {
    CHECK(p.x >= layer.x);
    CHECK(p.y >= layer.y);
    CHECK(p.x <= layer.x + layer.rgba.width);
    CHECK(p.y <= layer.y + layer.rgba.height);
  }
  // Deterministic: the same inputs give the same bytes.
  CHECK(mouth_interior_layer(photo, rig, face).rgba == layer.rgba);
}

TEST_CASE("mouth interior: grey photos get a grey layer, composited into the grey image") {
  const Image colour = test::test_picture(600, 600, 3);
  const Image grey = convert_channels(colour, 1);
  const Shape neutral = test::neutral_face(600, 600);
  const FaceRig rig = build_face_rig(neutral, 600, 600);
  const SynthesizedFace face = deform_face(rig, test::open_jaw(neutral, 0.3));
  const ImageLayer layer = mouth_interior_layer(grey, rig, face);
  REQUIRE_FALSE(layer.empty());
  std::size_t drawn = 0;
  for (int y = 0; y < layer.rgba.height; ++y)
    for (int x = 0; x < layer.rgba.width; ++x) {
      if (layer.rgba.at(x, y, 3) == 0) continue;
      ++drawn;
      CHECK(layer.rgba.at(x, y, 0) == layer.rgba.at(x, y, 1));
      CHECK(layer.rgba.at(x, y, 1) == layer.rgba.at(x, y, 2));
    }
  CHECK(drawn > 500);
  const Image out = render_face(grey, rig, face);
  CHECK(out.channels == 1);
  // Opaque layer pixels are the layer's grey exactly.
  const int cx = static_cast<int>(0.5 * (face.points[27].x + face.points[29].x));
  const int cy = static_cast<int>(0.5 * (face.points[27].y + face.points[29].y));
  REQUIRE(layer.rgba.at(cx - layer.x, cy - layer.y, 3) == 255);
  CHECK(out.at(cx, cy, 0) == layer.rgba.at(cx - layer.x, cy - layer.y, 0));
}

TEST_CASE("mouth interior: opened mouths on London faces no longer show stretched lips") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const auto set = FaceSet::load(*data / "london");
  const auto model = load_model(asset_path(kDefaultModel));
  struct Case {
    const char* name;
    EmotionVector emotion;
    double jaw = 0;  ///< > 0: an explicit shape, test::open_jaw(neutral, jaw), instead of the model
  };
  const Case cases[] = {{"surprised=1", {0, 0, 0, 0, 1, 0}},
                        {"fear=1", {0, 0, 0, 1, 0, 0}},
                        {"happy=1", {1, 0, 0, 0, 0, 0}},
                        {"jaw opened by 0.12 of the mouth width", {}, 0.12},
                        {"jaw opened by 0.3 of the mouth width", {}, 0.3}};
  constexpr double kMaxShare = 0.20;       // the issue's bar
  constexpr double kOpenedPx = 3.0;        // the issue's "parted by more than 3 px"
  for (const WarpMode mode : {WarpMode::triangles, WarpMode::smooth})
  for (const Case& c : cases) {
    CAPTURE(warp_mode_name(mode));
    SynthesisOptions options;
    options.warp = mode;
    int faces = 0, opened = 0, failing = 0;
    double worst = 0, sum_with = 0, sum_without = 0, min_without = 1;
    std::string worst_subject;
    for (const FacePair& pair : set.pairs("dlib")) {
      const Image photo = load_image(set.image_path(*pair.neutral));
      const Shape& neutral = pair.neutral->points;
      const FaceRig rig = build_face_rig(neutral, photo.width, photo.height, options);
      const SynthesizedFace face =
          c.jaw > 0 ? deform_face(rig, test::open_jaw(rig.neutral, c.jaw)) : synthesize_face(rig, *model, c.emotion);
      ++faces;
      if (parting_growth(neutral, face.points) <= kOpenedPx) continue;
      ++opened;
      const LipColour lips = lip_colour(photo, neutral);
      FaceRig plain = rig;
      plain.options.mouth_interior = false;
      const double with = share_in_lip_colour(render_face(photo, rig, face), rig, face, lips);
      const double without = share_in_lip_colour(render_face(photo, plain, face), rig, face, lips);
      INFO(std::string(c.name) << ", subject " << pair.neutral->subject << ": " << with << " with the layer, " << without
                  << " without");
      CHECK(with <= kMaxShare);
      failing += with > kMaxShare;
      if (with >= worst) worst = with, worst_subject = pair.neutral->subject;
      sum_with += with;
      sum_without += without;
      min_without = std::min(min_without, without);
    }
    CHECK(faces == 69);
    MESSAGE(std::setprecision(3) << warp_mode_name(mode) << ", " << std::string(c.name) << ": " << opened << " of " << faces << " faces parted by more than "
                                 << kOpenedPx << " px; pixels in the lips' colour: mean " << (opened ? sum_with / opened : 0)
                                 << " (worst " << worst << " on " << worst_subject << ", over 20%: " << failing << ") with the layer, mean "
                                 << (opened ? sum_without / opened : 0) << " (least " << min_without
                                 << ") without");
    if (c.jaw > 0) CHECK(opened == faces);  // the explicit shapes always open
  }
}

TEST_CASE("mouth interior: the astronaut's visible teeth keep their height when her mouth opens") {
  const Image photo = load_image(asset_path("faces/astronaut.png"));
  const Shape neutral = read_annotation(asset_path("faces/astronaut.fcp.json")).points;
  const FaceRig rig = build_face_rig(neutral, photo.width, photo.height);
  // The teeth's height: teeth_rows from the lips' mean luma (0) to the brightest pixel of
  // the neutral opening's centre column (1), averaged over the mouth's middle 17 columns,
  // between 4 rows above the upper inner lip line and the lower inner lip line
  // (exclusive): the lower lip's own highlight, as bright as the teeth in this photo,
  // stays out of the count.
  const LipColour lips = lip_colour(photo, neutral);
  const int x_mid = static_cast<int>(neutral[fcp("lip.inner.upper")].x);
  const LipOpening rest = inner_lip_opening(rig, neutral);
  double brightest = 0;
  for (int y = static_cast<int>(chain_y(rest.upper, x_mid + 0.5)); y < chain_y(rest.lower, x_mid + 0.5); ++y)
    brightest = std::max(brightest, luma(photo, x_mid, y));
  const double lip_luma = 0.299 * lips.mean[0] + 0.587 * lips.mean[1] + 0.114 * lips.mean[2];
  auto mean_band = [&](const Image& image, const LipOpening& opening) {
    double sum = 0;
    for (int x = x_mid - 8; x <= x_mid + 8; ++x) {
      const int y0 = static_cast<int>(chain_y(opening.upper, x + 0.5)) - 4;
      const int y1 = static_cast<int>(std::ceil(chain_y(opening.lower, x + 0.5) - 0.5)) - 1;
      sum += teeth_rows(image, x, y0, y1, lip_luma, brightest);
    }
    return sum / 17.0;
  };
  const double neutral_band = mean_band(photo, rest);
  MESSAGE("astronaut: neutral teeth " << neutral_band << " rows (lips' luma " << lip_luma << ", teeth " << brightest
                                      << ")");
  REQUIRE(neutral_band > 4.0);  // the photo shows her upper teeth
  for (double fraction : {0.1, 0.2, 0.3}) {
    const SynthesizedFace face = deform_face(rig, test::open_jaw(neutral, fraction));
    const LipOpening open = inner_lip_opening(rig, face.points);
    const double band = mean_band(render_face(photo, rig, face), open);
    FaceRig plain = rig;
    plain.options.mouth_interior = false;
    const double stretched = mean_band(render_face(photo, plain, face), open);
    MESSAGE("jaw opened by " << fraction << " of the mouth width: teeth band " << band << " rows with the layer, "
                             << stretched << " without");
    CHECK(std::abs(band - neutral_band) <= 0.1 * neutral_band);
    if (fraction >= 0.2) CHECK(stretched > 1.3 * neutral_band);  // the measure sees the stretch
  }
}

TEST_CASE("mouth interior: a closed mouth opens onto teeth under the upper lip and a dark cavity") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const auto set = FaceSet::load(*data / "london");
  int faces = 0;
  for (const FacePair& pair : set.pairs("dlib")) {
    if (++faces > 12) break;
    const Image photo = load_image(set.image_path(*pair.neutral));
    const Shape& neutral = pair.neutral->points;
    const FaceRig rig = build_face_rig(neutral, photo.width, photo.height);
    const SynthesizedFace face = deform_face(rig, test::open_jaw(neutral, 0.3));
    const Image out = render_face(photo, rig, face);
    const LipColour lips = lip_colour(photo, neutral);
    const double lip_luma = 0.299 * lips.mean[0] + 0.587 * lips.mean[1] + 0.114 * lips.mean[2];
    const Vec2 up = face.points[fcp("lip.inner.upper")], down = face.points[fcp("lip.inner.lower")];
    const double gap = down.y - up.y;
    INFO("subject " << pair.neutral->subject << ", gap " << gap << " px");
    // Teeth a few pixels under the upper lip: brighter than the lips; the middle of the
    // gap: darker than half the lips' luma.
    const int x = static_cast<int>(up.x);
    CHECK(luma(out, x, static_cast<int>(up.y + 0.06 * gap + 1.5)) > lip_luma + 10);
    CHECK(luma(out, x, static_cast<int>(up.y + 0.55 * gap)) < 0.5 * lip_luma);
  }
}

TEST_CASE("mouth interior: the photo's own teeth are told from lips dlib left apart (London 082, 126)") {
  // The astronaut shows her upper teeth: an opening mouth carries them. No London neutral
  // photo shows teeth (the six whose dlib inner lip lines lie 0.05 base or more apart,
  // 021 126 025 082 038 114, were looked at: closed lips), but on 082 and 126 the lips
  // between those lines are brighter than the dark skin around them, which brightness
  // alone took for teeth: their smiles showed lip pink inside the mouth.
  const Image astronaut = load_image(asset_path("faces/astronaut.png"));
  const FaceRig astronaut_rig =
      build_face_rig(read_annotation(asset_path("faces/astronaut.fcp.json")).points, astronaut.width, astronaut.height);
  CHECK(mouth_tones_show_teeth(sample_mouth_tones(astronaut, astronaut_rig)));

  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const auto set = FaceSet::load(*data / "london");
  int faces = 0, brighter_than_skin = 0;
  for (const FacePair& pair : set.pairs("dlib")) {
    const Image photo = load_image(set.image_path(*pair.neutral));
    const FaceRig rig = build_face_rig(pair.neutral->points, photo.width, photo.height);
    const MouthTones tones = sample_mouth_tones(photo, rig);
    CAPTURE(pair.neutral->subject);
    CHECK_FALSE(mouth_tones_show_teeth(tones));
    ++faces;
    // The old rule, brightness alone, for the record: it fires on exactly the two faces above.
    const double skin_luma = 0.299 * tones.skin[0] + 0.587 * tones.skin[1] + 0.114 * tones.skin[2];
    if (tones.opening_luma >= 0.9 * skin_luma) {
      ++brighter_than_skin;
      CHECK((pair.neutral->subject == "082" || pair.neutral->subject == "126"));
    }
  }
  CHECK(faces == 69);
  CHECK(brighter_than_skin == 2);
}
