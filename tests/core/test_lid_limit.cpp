// The lid limiter (lid_limit.h): a squint narrows the eye but never shuts it.
#include <cstddef>

#include "mien/emotion.h"
#include "mien/face_frame.h"
#include "mien/face_set.h"
#include "mien/lid_limit.h"
#include "mien/model.h"
#include "mien/synthesis.h"
#include "test_common.h"

using namespace mien;

namespace {

/// Each eye's opening (top minus bottom lid FCP along the face's up), base units.
std::pair<double, double> openings(const Shape& s) {
  const Shape n = FaceFrame::of(s).to_normalized(s);
  return {n[11].y - n[13].y, n[15].y - n[17].y};
}

EmotionVector at(const char* name, double t) {
  EmotionVector v{};
  v[static_cast<std::size_t>(emotion_index(name))] = t;
  return v;
}

}  // namespace

TEST_CASE("lid limit: a narrow eye keeps 40% of its opening under disgust, and nothing else moves") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const FaceSet set = FaceSet::load(*data / "london");
  const auto model = load_model(test::assets() / "models" / "additive.json");
  // London 112's eyes open 0.16 base (median 0.24): disgust's 1.8 AU9 would close them
  // by about 0.16.
  const FaceRecord* narrow = set.find("112", "neutral", "dlib");
  REQUIRE(narrow);
  const Shape& neutral = narrow->points;
  const Shape raw = model->synthesize(neutral, at("disgusted", 1.0));
  const auto [open_l, open_r] = openings(neutral);
  const auto [raw_l, raw_r] = openings(raw);
  CHECK(raw_l < (1 - kMaxLidClosure) * open_l);  // the model alone nearly shuts the eye
  const Shape limited = limit_lid_closure(neutral, raw);
  const auto [lim_l, lim_r] = openings(limited);
  CHECK(lim_l == doctest::Approx((1 - kMaxLidClosure) * open_l).epsilon(1e-9));
  CHECK(lim_r == doctest::Approx((1 - kMaxLidClosure) * open_r).epsilon(1e-9));
  CHECK(raw_r < lim_r);
  for (std::size_t i = 0; i < raw.size(); ++i)
    if (i != 11 && i != 13 && i != 15 && i != 17) CHECK(limited[i] == raw[i]);
  // The lids still move the way the model moves them, only less far.
  for (std::size_t i : {11u, 13u, 15u, 17u}) {
    const Vec2 m = raw[i] - neutral[i], l = limited[i] - neutral[i];
    CHECK(glm::length(l) < glm::length(m));
    CHECK(l.x * m.y - l.y * m.x == doctest::Approx(0.0).epsilon(1e-9));
  }
  // synthesize_face applies it: every front end gets the open eye.
  const FaceRig rig = build_face_rig(neutral, 675, 675);
  const auto [syn_l, syn_r] = openings(synthesize_face(rig, *model, at("disgusted", 1.0)).points);
  CHECK(syn_l >= (1 - kMaxLidClosure) * open_l - 1e-9);
  CHECK(syn_r >= (1 - kMaxLidClosure) * open_r - 1e-9);
}

TEST_CASE("lid limit: a smile, a wide eye and other schemas come back bit for bit") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const FaceSet set = FaceSet::load(*data / "london");
  const auto model = load_model(test::assets() / "models" / "additive.json");
  const FaceRecord* wide = set.find("026", "neutral", "dlib");  // eyes open 0.32 base
  REQUIRE(wide);
  for (const char* e : {"happy", "angry", "sad", "fear", "surprised"}) {
    CAPTURE(e);
    const Shape raw = model->synthesize(wide->points, at(e, 1.0));
    CHECK(limit_lid_closure(wide->points, raw) == raw);
  }
  // Every London face's smile (the measured happy) is left alone.
  int smiles = 0;
  for (const FacePair& p : set.pairs("dlib", "smile", "neutral")) {
    const Shape raw = model->synthesize(p.neutral->points, at("happy", 1.0));
    smiles += limit_lid_closure(p.neutral->points, raw) == raw;
  }
  CHECK(smiles == 69);
  const Shape three = {{0, 0}, {1, 0}, {0, 1}};
  const Shape moved = {{0, 0}, {1, 0}, {0, 0.5}};
  CHECK(limit_lid_closure(three, moved) == moved);
}
