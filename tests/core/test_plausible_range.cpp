// Plausible over the whole slider range (issue 8 item 3): every emotion at every value
// the sliders offer (kEmotionRange, in steps of 0.01) and the paper's five mixtures at
// (1, 1), on every London face and every bundled face, synthesized the way every front
// end does it (synthesize_face): no folded triangle, no FCP moved further than a stated
// bound, and a smooth, monotone response along each slider.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "mien/annotation.h"
#include "mien/brow_floor.h"
#include "mien/brow_limit.h"
#include "mien/emotion.h"
#include "mien/face_frame.h"
#include "mien/face_set.h"
#include "mien/fold_limit.h"
#include "mien/image.h"
#include "mien/jaw_limit.h"
#include "mien/lid_limit.h"
#include "mien/model.h"
#include "mien/synthesis.h"
#include "test_common.h"
#include "core/emotion_vectors.h"

using namespace mien;

namespace {

// Bounds, in base units (the inner eye corner distance, ~32 mm). The largest apex motion
// of one emotion is surprise's jaw drop, 0.77 base at the lower lip (1.4 AU26, 25 mm; it
// was 0.55 with 1.0 AU26, and the bound 0.6, until the jaw limiter): the single bound is
// the jaw limiter's knee (jaw_limit.h), below which every single emotion's jaw is the
// model's. A mixture of two emotions may add two such motions; the jaw limiter bends
// their sum towards kMaxJawDrop (1.3 base), and fear + surprised, the widest, opens the
// mouth 0.99 base (1.05 without the limiter).
constexpr double kSingleBound = kJawKnee;
constexpr double kMixtureBound = 1.0;
// Smooth: no FCP moves further than this between slider values 0.01 apart (a slope of 4
// base per unit; the steepest degree curve, c(0.9 -> 1.0), moves surprise's lower lip
// at 1.2 base per unit).
constexpr double kStepBound = 0.04;
constexpr double kStep = 0.01;
// Monotone: the synthesized shape's projection on its apex motion never falls back by
// more than this share of the apex. Only the fold limiter falls back at all: where it
// holds a thin lip (London 021, happy 0.95-0.98) the measured smile's direction still
// turns under it, and the projection falls by up to 1.1% of the apex (0.2 px).
constexpr double kMonotoneSlack = 0.02;

struct TestFace {
  std::string name;
  Shape points;
  int width = 0;
  int height = 0;
};

/// The London neutrals (dlib) when data/ is present, and every bundled face.
std::vector<TestFace> faces() {
  std::vector<TestFace> out;
  if (auto data = test::shared_data()) {
    const FaceSet set = FaceSet::load(*data / "london");
    for (const FaceRecord* r : set.by_source("dlib")) {
      if (r->expression != "neutral") continue;
      const Image img = load_image(set.image_path(*r));
      out.push_back({"london " + r->subject, r->points, img.width, img.height});
    }
  } else {
    MESSAGE("SKIPPED (London part): data/ is absent (set MIEN_SHARED_DATA to run it)");
  }
  for (const auto& entry : std::filesystem::directory_iterator(test::assets() / "faces")) {
    const std::string file = entry.path().filename().string();
    const std::string suffix = ".fcp.json";
    if (file.size() <= suffix.size() || file.compare(file.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    const Annotation a = read_annotation(entry.path());
    const Image img = load_image(entry.path().parent_path() / a.image);
    out.push_back({"bundled " + file, a.points, img.width, img.height});
  }
  return out;
}

/// Largest FCP distance between two shapes, in base units of the neutral face.
double largest_move(const Shape& a, const Shape& b, double base) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, glm::distance(a[i], b[i]) / base);
  return m;
}

/// The paper's five mixtures at (1, 1): happy+sad, sad+angry, angry+fear, fear+surprised,
/// happy+surprised.
std::vector<EmotionVector> paper_mixtures() {
  const char* pairs[5][2] = {{"happy", "sad"}, {"sad", "angry"}, {"angry", "fear"}, {"fear", "surprised"},
                             {"happy", "surprised"}};
  std::vector<EmotionVector> mixtures;
  for (const auto& p : pairs) {
    EmotionVector v{};
    v[static_cast<std::size_t>(emotion_index(p[0]))] = 1.0;
    v[static_cast<std::size_t>(emotion_index(p[1]))] = 1.0;
    mixtures.push_back(v);
  }
  return mixtures;
}

using mien::test::single;

struct Tally {
  int folded = 0;          // results with a folded triangle
  int over_bound = 0;      // results with an FCP beyond its bound
  int rough = 0;           // steps beyond kStepBound
  int backsteps = 0;       // steps that move back along the apex direction at all
  int not_monotone = 0;    // ... by more than kMonotoneSlack
  int limited = 0;         // results the limiters changed (synthesize_face != the model)
  double largest = 0.0;    // base
  double largest_step = 0.0;
};

/// Every emotion over the range in steps of kStep and the five mixtures, on one face.
void check_face(const TestFace& face, const ExpressionModel& model, Tally& tally) {
  const FaceRig rig = build_face_rig(face.points, face.width, face.height);
  const Shape& neutral = rig.neutral;  // the given points, touching inner lips as one
  const double base = FaceFrame::of(neutral).base;
  for (std::size_t e = 0; e < kEmotionCount; ++e) {
    const Shape apex = synthesize_face(rig, model, single(e, kEmotionRange.max)).points;
    std::vector<double> direction;  // the apex motion, the direction a slider moves along
    for (std::size_t i = 0; i < apex.size(); ++i)
      direction.insert(direction.end(), {apex[i].x - neutral[i].x, apex[i].y - neutral[i].y});
    double apex_along = 0.0;
    for (double v : direction) apex_along += v * v;
    Shape previous = neutral;
    double previous_along = 0.0;
    const int steps = static_cast<int>(std::lround((kEmotionRange.max - kEmotionRange.min) / kStep));
    for (int k = 0; k <= steps; ++k) {
      const double t = kEmotionRange.min + k * kStep;
      const Shape raw = model.synthesize(rig.neutral, single(e, t));
      const SynthesizedFace f = synthesize_face(rig, model, single(e, t));
      tally.folded += !f.foldovers.empty();
      tally.limited += f.points != raw;
      const double move = largest_move(f.points, neutral, base);
      tally.largest = std::max(tally.largest, move);
      tally.over_bound += move > kSingleBound;
      const double step = largest_move(f.points, previous, base);
      tally.largest_step = std::max(tally.largest_step, step);
      if (step > kStepBound && tally.rough++ < 3)
        MESSAGE(face.name << ": " << kEmotionNames[e] << " jumps " << step << " base at " << t);
      double along = 0.0;
      for (std::size_t i = 0; i < f.points.size(); ++i)
        along += (f.points[i].x - neutral[i].x) * direction[2 * i] +
                 (f.points[i].y - neutral[i].y) * direction[2 * i + 1];
      if (along < previous_along - 1e-12 * apex_along) ++tally.backsteps;
      if (along < previous_along - kMonotoneSlack * apex_along) {
        if (tally.not_monotone++ < 5)
          MESSAGE(face.name << ": " << kEmotionNames[e] << " at " << t << " moves back along its apex direction by "
                            << (previous_along - along) / apex_along << " of the apex");
      }
      previous = f.points;
      previous_along = along;
    }
  }
  for (const EmotionVector& v : paper_mixtures()) {
    const SynthesizedFace f = synthesize_face(rig, model, v);
    tally.folded += !f.foldovers.empty();
    tally.limited += f.points != model.synthesize(rig.neutral, v);
    const double move = largest_move(f.points, neutral, base);
    tally.largest = std::max(tally.largest, move);
    tally.over_bound += move > kMixtureBound;
  }
}

}  // namespace

TEST_CASE("plausible range: the offered range is neutral to apex") {
  // The range is where the models interpolate (they are trained on [0, 1]); past it the
  // paper's RBN1 moves an FCP by metres of face (see emotion.h).
  CHECK(kEmotionRange.min == 0.0);
  CHECK(kEmotionRange.max == 1.0);
}

TEST_CASE("plausible range: every bundled model, every emotion over the range and the mixtures, every face") {
  const std::vector<TestFace> all = faces();
  REQUIRE(!all.empty());
  for (const std::string kind : {"additive", "rbn2", "rbn1"}) {
    CAPTURE(kind);
    const auto model = load_model(test::assets() / "models" / (kind + ".json"));
    Tally tally;
    for (const TestFace& face : all) {
      CAPTURE(face.name);
      check_face(face, *model, tally);
    }
    MESSAGE(kind << " on " << all.size() << " faces: folded " << tally.folded << ", over bound " << tally.over_bound
                 << ", largest move " << tally.largest << " base, largest step " << tally.largest_step
                 << " base, rough steps " << tally.rough << ", back steps " << tally.backsteps << " (beyond the slack "
                 << tally.not_monotone << ")"
                 << ", changed by the limiters (lid, brow, jaw, fold) " << tally.limited);
    CHECK(tally.folded == 0);
    if (kind == "rbn1") {
      // The paper's RBN1 swings between its neutral and its first happy degree (0.6): its
      // exact interpolation of nearly equal Gaussians (cond 1.9e7) moves the mouth by
      // 0.65 base at happy = 0.1 (README, "RBN1 and mixtures"). The fold limiter keeps it
      // from folding; its bound and smoothness are its own, measured, not promised (its
      // largest move, 0.78 base, now falls under the single bound raised for surprise's
      // jaw; its swing shows as rough steps).
      CHECK(tally.rough > 0);
      continue;
    }
    CHECK(tally.over_bound == 0);
    CHECK(tally.rough == 0);
    CHECK(tally.not_monotone == 0);
  }
}

TEST_CASE("plausible range: the fold limiter holds thin lips where they touch, and leaves other faces alone") {
  // London 021 has the thinnest upper lip of the set (0.04 base; median 0.17): an angry
  // mouth presses the red of the lips 0.07 base thinner, which on this face would
  // pass the outer upper lip through the inner one.
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const FaceSet set = FaceSet::load(*data / "london");
  const auto model = load_model(test::assets() / "models" / "additive.json");
  const EmotionVector angry = single(static_cast<std::size_t>(emotion_index("angry")), 1.0);
  const FaceRecord* thin = set.find("021", "neutral", "dlib");
  REQUIRE(thin);
  const FaceRig rig = build_face_rig(thin->points, 675, 675);
  // What synthesize_face hands the fold limiter: the model's shape through the lid, brow
  // floor, brow gap and jaw limiters (synthesis.cpp). The brow floor (brow_floor.h) keeps
  // angry's frown off this face's lids, which the fold limiter held before it.
  const auto before_folds = [&](const Shape& n) {
    return limit_jaw_drop(n, limit_brow_gap(n, limit_brow_descent(n, limit_lid_closure(n, model->synthesize(n, angry)))));
  };
  const Shape raw = before_folds(rig.neutral);
  CHECK_FALSE(deform_face(rig, raw).foldovers.empty());   // the limiters' shape folds
  CHECK_FALSE(keeps_triangles(rig.fcp_mesh, rig.neutral, raw));
  const Shape limited = limit_folds(rig.fcp_mesh, rig.neutral, raw);
  CHECK(keeps_triangles(rig.fcp_mesh, rig.neutral, limited));
  CHECK(deform_face(rig, limited).foldovers.empty());
  // Only the mouth was held back; the brows and eyes move as the limiters say.
  for (int i : Schema::fcp30().group("brows")) CHECK(limited[static_cast<std::size_t>(i)] == raw[static_cast<std::size_t>(i)]);
  for (int i : Schema::fcp30().group("eyes")) CHECK(limited[static_cast<std::size_t>(i)] == raw[static_cast<std::size_t>(i)]);
  // A typical face (001, upper lip 0.17 base) is left exactly as the limiters say.
  const FaceRecord* typical = set.find("001", "neutral", "dlib");
  REQUIRE(typical);
  const FaceRig rig1 = build_face_rig(typical->points, 675, 675);
  const Shape raw1 = before_folds(rig1.neutral);
  CHECK(limit_folds(rig1.fcp_mesh, rig1.neutral, raw1) == raw1);
  CHECK(synthesize_face(rig1, *model, angry).points == raw1);
}

TEST_CASE("plausible range: touching inner lips are one point for the mesh, and still exact at neutral") {
  // London 041's dlib inner lower lip lies 0.019 base ABOVE its inner upper lip (a
  // detector's pixel); 016's lie on one line side by side. Opening the mouth turned the
  // mouth's own triangles over on 13 of 69 faces before mesh_landmarks.
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const FaceSet set = FaceSet::load(*data / "london");
  const auto& schema = Schema::fcp30();
  const auto upper = static_cast<std::size_t>(schema.index_of("lip.inner.upper"));
  const auto lower = static_cast<std::size_t>(schema.index_of("lip.inner.lower"));
  for (const char* subject : {"041", "016"}) {
    CAPTURE(subject);
    const FaceRecord* r = set.find(subject, "neutral", "dlib");
    REQUIRE(r);
    const Shape m = mesh_landmarks(r->points);
    const Vec2 mid = 0.5 * (r->points[upper] + r->points[lower]);
    CHECK(m[lower] == mid);
    CHECK(m[upper] == mid);
    for (std::size_t i = 0; i < m.size(); ++i)
      if (i != lower && i != upper) CHECK(m[i] == r->points[i]);
    const FaceRig rig = build_face_rig(r->points, 675, 675, {WarpMode::triangles, true, true});  // vertices = points
    CHECK(rig.neutral == m);
    // Unmoved: the reference mesh exactly (so all sliders at zero warp nothing).
    CHECK(deform_face(rig, rig.neutral).moved == rig.mesh.vertices);
    Shape open = rig.neutral;
    open[lower].y += 5.0;  // the inner lower lip drops 5 px (041: 9.5 px above the outer one)
    const SynthesizedFace f = deform_face(rig, open);
    CHECK(f.foldovers.empty());
    CHECK(f.moved[lower] == mid + Vec2{0.0, 5.0});
  }
  // Lips apart (021: 0.21 base) are left where they are.
  const FaceRecord* apart = set.find("021", "neutral", "dlib");
  REQUIRE(apart);
  CHECK(mesh_landmarks(apart->points) == apart->points);
}

TEST_CASE("plausible range: the smooth warp folds nothing either, derived points included") {
  // The smooth mode's dense mesh follows a field through the FCPs, the eyelids and the
  // derived points (chin, jaw, cheeks, nose, nasolabial); the bundled default model over
  // the range in steps of 0.05 and the five mixtures, on every face.
  const std::vector<TestFace> all = faces();
  REQUIRE(!all.empty());
  const auto model = load_model(test::assets() / "models" / "additive.json");
  int folded = 0, results = 0;
  for (const TestFace& face : all) {
    CAPTURE(face.name);
    const FaceRig rig = build_face_rig(face.points, face.width, face.height, {WarpMode::smooth, true, false});
    std::vector<EmotionVector> cases;
    for (std::size_t e = 0; e < kEmotionCount; ++e)
      for (int k = 1; k <= 20; ++k) cases.push_back(single(e, kEmotionRange.max * k / 20.0));
    for (const EmotionVector& v : paper_mixtures()) cases.push_back(v);
    for (const EmotionVector& v : cases) {
      const SynthesizedFace f = synthesize_face(rig, *model, v);
      ++results;
      if (!f.foldovers.empty() && folded++ < 5) MESSAGE(face.name << ": " << format_emotion(v) << " folds " << f.foldovers.size());
    }
  }
  MESSAGE("smooth warp, additive: " << folded << " of " << results << " results fold");
  CHECK(folded == 0);
}
