// The brow-gap limiter (brow_limit.h): mixed frowns draw the brows together but never
// into one.
#include <algorithm>
#include <array>
#include <string>
#include <cmath>
#include <cstddef>
#include <vector>

#include "mien/annotation.h"
#include "mien/brow_limit.h"
#include "mien/defaults.h"
#include "mien/emotion.h"
#include "mien/face_frame.h"
#include "mien/face_set.h"
#include "mien/model.h"
#include "mien/synthesis.h"
#include "test_common.h"
#include "core/emotion_vectors.h"

using namespace mien;
using mien::test::named;

namespace {

/// Motion of point i along (x) and across (y) the neutral face's eye line, base units.
Vec2 motion_in_frame(const Shape& neutral, const Shape& s, std::size_t i) {
  const FaceFrame f = FaceFrame::of(neutral);
  return f.to_normalized(s[i]) - f.to_normalized(neutral[i]);
}

bool is_brow_follower(std::size_t i) { return i >= 3 && i <= 6; }

}  // namespace

TEST_CASE("brow limit: sad + angry and angry + fear keep 45% of the brows' gap on every London face") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const FaceSet set = FaceSet::load(*data / "london");
  const auto model = load_model(test::assets() / "models" / "additive.json");
  int held = 0, faces = 0;
  double raw_least = 1.0;
  for (const FaceRecord* r : set.by_source("dlib")) {
    if (r->expression != "neutral") continue;
    CAPTURE(r->subject);
    ++faces;
    const Shape& neutral = r->points;
    const double gap = brow_gap(neutral, neutral);
    for (const EmotionVector& v : {named("sad", 1, "angry", 1), named("angry", 1, "fear", 1)}) {
      CAPTURE(format_emotion(v));
      const Shape raw = model->synthesize(neutral, v);
      const Shape limited = limit_brow_gap(neutral, raw);
      const double raw_gap = brow_gap(neutral, raw) / gap;
      raw_least = std::min(raw_least, raw_gap);
      if (raw_gap >= kMinBrowGap) {
        CHECK(limited == raw);
        continue;
      }
      ++held;
      CHECK(brow_gap(neutral, limited) / gap == doctest::Approx(kMinBrowGap).epsilon(1e-9));
      for (std::size_t i = 0; i < raw.size(); ++i) {
        if (!is_brow_follower(i)) {
          CHECK(limited[i] == raw[i]);
          continue;
        }
        // The vertical motion is the model's; the motion along the eye line is the
        // model's, scaled by one factor in (0, 1) for all four points.
        const Vec2 m = motion_in_frame(neutral, raw, i), l = motion_in_frame(neutral, limited, i);
        CHECK(l.y == doctest::Approx(m.y).epsilon(1e-9));
        CHECK(std::abs(l.x) < std::abs(m.x));
        const Vec2 m4 = motion_in_frame(neutral, raw, 4), l4 = motion_in_frame(neutral, limited, 4);
        CHECK(l.x * m4.x == doctest::Approx(m.x * l4.x).epsilon(1e-9));
      }
    }
  }
  CHECK(faces == 69);
  // Without the limiter the mixtures leave 14-22% of the gap (the two V's meet); every
  // one of these 138 results is held.
  MESSAGE("least raw gap " << raw_least << " of neutral; held " << held << " of " << 2 * faces);
  CHECK(raw_least < 0.25);
  CHECK(held == 2 * faces);
}

TEST_CASE("brow limit: a single emotion is held only where it would pinch, every smile comes back bit for bit") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const FaceSet set = FaceSet::load(*data / "london");
  const auto model = load_model(test::assets() / "models" / "additive.json");
  // The London brows' inner ends lie 0.40-0.94 base apart (median 0.62; the bundled
  // default face 0.73). Angry's AU4 pulls them 0.37 base together, fear's 0.38, sad's
  // 0.27 (both sides): on the median face angry alone leaves 41%, on London 117 9% (the
  // brows meet), so on narrow brows a single frown is held too. The others pull less.
  std::array<int, kEmotionCount> held{};
  for (const FaceRecord* r : set.by_source("dlib")) {
    if (r->expression != "neutral") continue;
    CAPTURE(r->subject);
    const double gap = brow_gap(r->points, r->points);
    for (std::size_t e = 0; e < kEmotionCount; ++e)
      for (int k = 1; k <= 10; ++k) {
        const Shape raw = model->synthesize(r->points, named(kEmotionNames[e].data(), k / 10.0));
        const Shape limited = limit_brow_gap(r->points, raw);
        if (brow_gap(r->points, raw) >= kMinBrowGap * gap) {
          CHECK(limited == raw);
        } else {
          held[e] += k == 10;
          CHECK(brow_gap(r->points, limited) / gap == doctest::Approx(kMinBrowGap).epsilon(1e-9));
        }
      }
  }
  MESSAGE("held at 1 (of 69 faces): sad " << held[1] << ", angry " << held[2] << ", fear " << held[3]);
  CHECK(held[0] == 0);  // happy
  CHECK(held[4] == 0);  // surprised
  CHECK(held[5] == 0);  // disgusted
  CHECK(held[2] > 20);  // angry: more than a few narrow faces
  CHECK(held[1] < held[2]);
  int smiles = 0;
  for (const FacePair& p : set.pairs("dlib", "smile", "neutral")) {
    const Shape raw = model->synthesize(p.neutral->points, named("happy", 1.0));
    smiles += limit_brow_gap(p.neutral->points, raw) == raw;
  }
  CHECK(smiles == 69);
}

TEST_CASE("brow limit: on the bundled default face every single emotion but angry comes back bit for bit") {
  // Its brows lie 0.73 base apart: fear alone leaves 48% of the gap. Angry's frown (1.8
  // AU4 since the brow floor, brow_floor.h, keeps its lowered brows off the lids) pulls
  // them in 0.27 base each and is held from about 0.8 on.
  const Annotation a = read_annotation(test::assets() / kDefaultFacePoints);
  const auto model = load_model(test::assets() / "models" / "additive.json");
  const double gap = brow_gap(a.points, a.points);
  int angry_held = 0;
  for (std::size_t e = 0; e < kEmotionCount; ++e)
    for (int k = 1; k <= 100; ++k) {
      const Shape raw = model->synthesize(a.points, named(kEmotionNames[e].data(), k / 100.0));
      const Shape limited = limit_brow_gap(a.points, raw);
      if (kEmotionNames[e] != "angry") {
        CHECK(limited == raw);
        continue;
      }
      angry_held += limited != raw;
      CHECK(brow_gap(a.points, limited) >= kMinBrowGap * gap - 1e-9);
    }
  MESSAGE("angry held on the bundled face at " << angry_held << " of 100 slider values");
  CHECK(angry_held > 0);
  CHECK(angry_held < 40);
}

TEST_CASE("brow limit: along a slider the gap shrinks, then holds, the bundled face through synthesize_face") {
  const Annotation a = read_annotation(test::assets() / kDefaultFacePoints);
  const auto model = load_model(test::assets() / "models" / "additive.json");
  const Shape& neutral = a.points;
  const double gap = brow_gap(neutral, neutral);
  // angry at 1, fear from 0 to 1: the limiter engages part way and the gap then stays at
  // the minimum; the inner brows' motion never turns back (continuous, monotone).
  double previous_gap = 0.0, previous_in = 0.0;
  bool engaged = false;
  for (int k = 0; k <= 100; ++k) {
    CAPTURE(k);
    const Shape raw = model->synthesize(neutral, named("angry", 1.0, "fear", k / 100.0));
    const Shape limited = limit_brow_gap(neutral, raw);
    const double g = brow_gap(neutral, limited);
    const double in = motion_in_frame(neutral, limited, 4).x;  // + = towards the midline
    CHECK(g >= kMinBrowGap * gap * (1 - 1e-12));
    if (k > 0) {
      CHECK(g <= previous_gap + 1e-12);
      CHECK(in >= previous_in - 1e-12);
      CHECK(previous_gap - g < 0.01 * gap);  // no jump: fear's 0.01 pulls 0.4% of the gap
    }
    engaged = engaged || limited != raw;
    previous_gap = g;
    previous_in = in;
  }
  CHECK(engaged);
  CHECK(previous_gap == doctest::Approx(kMinBrowGap * gap).epsilon(1e-9));
  // synthesize_face applies it: every front end gets the two brows.
  const FaceRig rig = build_face_rig(neutral, 675, 675);
  for (const EmotionVector& v : {named("sad", 1, "angry", 1), named("angry", 1, "fear", 1)}) {
    const Shape points = synthesize_face(rig, *model, v).points;
    CHECK(brow_gap(neutral, points) >= kMinBrowGap * gap * (1 - 1e-9));
  }
  // Shapes other than FCP30 are left alone.
  const Shape three = {{0, 0}, {1, 0}, {0, 1}};
  const Shape moved = {{0, 0}, {1, 0}, {0, 0.5}};
  CHECK(limit_brow_gap(three, moved) == moved);
}

TEST_CASE("brow limit: the paper's five mixtures on the bundled default face") {
  // Its inner brow ends lie 43 px apart. Without the limiter sad + angry left 5.6 px,
  // angry + fear -1.0 px (crossed over: one V), fear + surprised 17.8 px (41%).
  const Annotation a = read_annotation(test::assets() / kDefaultFacePoints);
  const auto model = load_model(test::assets() / "models" / "additive.json");
  const Shape& n = a.points;
  const double base = FaceFrame::of(n).base;
  const double gap = brow_gap(n, n);
  CHECK(gap * base == doctest::Approx(43.06).epsilon(1e-3));
  const char* pairs[][2] = {{"happy", "sad"}, {"sad", "angry"}, {"angry", "fear"}, {"fear", "surprised"},
                            {"happy", "surprised"}};
  for (const auto& p : pairs) {
    const std::string name = std::string(p[0]) + "+" + p[1];
    CAPTURE(name);
    const Shape raw = model->synthesize(n, named(p[0], 1, p[1], 1));
    const Shape limited = limit_brow_gap(n, raw);
    const double g = brow_gap(n, raw), l = brow_gap(n, limited);
    MESSAGE(name << ": " << g * base << " -> " << l * base << " px (points 4-5: "
                 << glm::distance(raw[4], raw[5]) << " -> " << glm::distance(limited[4], limited[5]) << " px)");
    if (g >= kMinBrowGap * gap) CHECK(limited == raw);
    else CHECK(l * base == doctest::Approx(kMinBrowGap * 43.06).epsilon(1e-3));
  }
}
