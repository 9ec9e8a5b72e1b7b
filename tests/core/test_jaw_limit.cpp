// The jaw limiter (jaw_limit.h): a mixture's jaw opens less than the sum of its parts,
// never past what a jaw can open; a single emotion's jaw is the model's.
#include <cmath>
#include <cstddef>
#include <string>

#include "mien/annotation.h"
#include "mien/defaults.h"
#include "mien/emotion.h"
#include "mien/face_frame.h"
#include "mien/face_set.h"
#include "mien/jaw_limit.h"
#include "mien/model.h"
#include "mien/synthesis.h"
#include "test_common.h"
#include "core/emotion_vectors.h"

using namespace mien;
using mien::test::named;

namespace {

bool is_lower_lip(std::size_t i) { return i == 23 || i == 24 || i == 25 || i == 29; }

}  // namespace

TEST_CASE("jaw limit: the curve is the identity to the knee, then bends smoothly under the jaw's limit") {
  for (double d : {-0.3, 0.0, 0.2, 0.55, 0.7999, kJawKnee}) CHECK(limited_jaw_drop(d) == d);
  // C1 at the knee: the slope just above it is 1.
  const double h = 1e-6;
  CHECK((limited_jaw_drop(kJawKnee + h) - kJawKnee) / h == doctest::Approx(1.0).epsilon(1e-5));
  double previous = limited_jaw_drop(kJawKnee);
  for (int k = 1; k <= 400; ++k) {
    const double d = kJawKnee + 0.01 * k;
    const double f = limited_jaw_drop(d);
    CHECK(f > previous);            // monotone
    CHECK(f < d);                   // holds back
    CHECK(f < kMaxJawDrop);         // never reaches the limit
    CHECK(f - previous <= 0.01);    // never steeper than the model
    previous = f;
  }
  CHECK(limited_jaw_drop(10.0) > kMaxJawDrop - 1e-6);
}

TEST_CASE("jaw limit: fear + surprised opens less than its parts' sum on every London face, the rest is the model's") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const FaceSet set = FaceSet::load(*data / "london");
  const auto model = load_model(test::assets() / "models" / "additive.json");
  const EmotionVector v = named("fear", 1, "surprised", 1);
  int faces = 0;
  for (const FaceRecord* r : set.by_source("dlib")) {
    if (r->expression != "neutral") continue;
    CAPTURE(r->subject);
    ++faces;
    const Shape& n = r->points;
    const Shape raw = model->synthesize(n, v);
    const Shape limited = limit_jaw_drop(n, raw);
    const double d = jaw_drop(n, raw);
    REQUIRE(d > kJawKnee);  // the two jaws together pass the knee
    CHECK(jaw_drop(n, limited) == doctest::Approx(limited_jaw_drop(d)).epsilon(1e-9));
    CHECK(jaw_drop(n, limited) < kMaxJawDrop);
    const FaceFrame f = FaceFrame::of(n);
    const double s = limited_jaw_drop(d) / d;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (!is_lower_lip(i)) {
        CHECK(limited[i] == raw[i]);
        continue;
      }
      // Sideways motion kept, the vertical scaled by the one factor.
      const Vec2 m = f.to_normalized(raw[i]) - f.to_normalized(n[i]);
      const Vec2 l = f.to_normalized(limited[i]) - f.to_normalized(n[i]);
      CHECK(l.x == doctest::Approx(m.x).epsilon(1e-9));
      CHECK(l.y == doctest::Approx(s * m.y).epsilon(1e-9));
    }
  }
  CHECK(faces == 69);
}

TEST_CASE("jaw limit: every single emotion over the range comes back bit for bit, on every face") {
  // Drops are in base units, the same on every face: the strongest single jaw (surprise's)
  // stays under the knee.
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const FaceSet set = FaceSet::load(*data / "london");
  const auto model = load_model(test::assets() / "models" / "additive.json");
  double largest = 0.0;
  int results = 0, unchanged = 0;
  for (const FaceRecord* r : set.by_source("dlib")) {
    if (r->expression != "neutral") continue;
    for (std::size_t e = 0; e < kEmotionCount; ++e)
      for (int k = 1; k <= 20; ++k) {
        const Shape raw = model->synthesize(r->points, named(kEmotionNames[e].data(), k / 20.0));
        largest = std::max(largest, jaw_drop(r->points, raw));
        ++results;
        unchanged += limit_jaw_drop(r->points, raw) == raw;
      }
  }
  MESSAGE("singles: largest lower lip drop " << largest << " base over " << results << " results");
  CHECK(largest <= kJawKnee);
  CHECK(unchanged == results);
}

TEST_CASE("jaw limit: along a slider the jaw opens steadily, synthesize_face applies it") {
  const Annotation a = read_annotation(test::assets() / kDefaultFacePoints);
  const auto model = load_model(test::assets() / "models" / "additive.json");
  const Shape& n = a.points;
  double previous = 0.0;
  bool engaged = false;
  for (int k = 0; k <= 100; ++k) {
    CAPTURE(k);
    const Shape raw = model->synthesize(n, named("surprised", 1.0, "fear", k / 100.0));
    const Shape limited = limit_jaw_drop(n, raw);
    const double d = jaw_drop(n, limited);
    if (k > 0) {
      CHECK(d >= previous - 1e-12);
      CHECK(d - previous < 0.02);  // no jump
    }
    CHECK(d < kMaxJawDrop);
    engaged = engaged || limited != raw;
    previous = d;
  }
  CHECK(engaged);
  // synthesize_face applies it: on the triangle warp, whose fold limiter leaves this face's
  // mouth alone, exactly; on the smooth warp never more open (its fold limiter over the
  // paper's FCP mesh may hold fear's stretched mouth back further).
  const EmotionVector v = named("fear", 1, "surprised", 1);
  const FaceRig triangles = build_face_rig(n, 675, 675, {WarpMode::triangles});
  const double raw = jaw_drop(triangles.neutral, model->synthesize(triangles.neutral, v));
  CHECK(jaw_drop(triangles.neutral, synthesize_face(triangles, *model, v).points) ==
        doctest::Approx(limited_jaw_drop(raw)).epsilon(1e-9));
  const FaceRig smooth = build_face_rig(n, 675, 675, {WarpMode::smooth});
  CHECK(jaw_drop(smooth.neutral, synthesize_face(smooth, *model, v).points) <= limited_jaw_drop(raw) + 1e-9);
  // Shapes other than FCP30 are left alone.
  const Shape three = {{0, 0}, {1, 0}, {0, 1}};
  const Shape moved = {{0, 0}, {1, 0}, {0, 3}};
  CHECK(limit_jaw_drop(three, moved) == moved);
}
