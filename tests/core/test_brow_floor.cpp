// The brow floor (brow_floor.h): lowered brows come down onto the lids, never through
// them; raised brows and brows lowered no nearer than the knee are the model's.
#include <cmath>
#include <cstddef>
#include <string>

#include "mien/brow_floor.h"
#include "mien/emotion.h"
#include "mien/face_frame.h"
#include "mien/face_set.h"
#include "mien/model.h"
#include "mien/synthesis.h"
#include "test_common.h"
#include "core/emotion_vectors.h"

using namespace mien;
using mien::test::single;

TEST_CASE("brow floor: the curve is the identity to the knee, then bends smoothly towards the floor") {
  for (double c : {0.9, 0.5, 0.31, kBrowKnee}) CHECK(limited_brow_clearance(c) == c);
  // C1 at the knee: the slope just below it is 1.
  const double h = 1e-6;
  CHECK((kBrowKnee - limited_brow_clearance(kBrowKnee - h)) / h == doctest::Approx(1.0).epsilon(1e-5));
  double previous = limited_brow_clearance(kBrowKnee);
  for (int k = 1; k <= 100; ++k) {
    const double c = kBrowKnee - 0.01 * k;
    const double f = limited_brow_clearance(c);
    CHECK(f < previous);           // monotone: a brow pulled further down still comes down
    CHECK(f > c);                  // holds back
    CHECK(f > kBrowFloor);         // never reaches the floor
    CHECK(previous - f <= 0.01);   // never steeper than the model
    previous = f;
  }
  CHECK(limited_brow_clearance(-10.0) < kBrowFloor + 1e-6);
  // A knee of its own (a face whose brows sit under kBrowKnee at rest): the same shape.
  CHECK(limited_brow_clearance(0.2, 0.2, 0.1) == 0.2);
  CHECK(limited_brow_clearance(0.1, 0.2, 0.1) == doctest::Approx(0.1 + 0.1 * std::exp(-1.0)));
}

TEST_CASE("brow floor: on every London face the frown stops above the lids, vertically only, the rest is the model's") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const FaceSet set = FaceSet::load(*data / "london");
  const auto model = load_model(test::assets() / "models" / "additive.json");
  const std::size_t angry = static_cast<std::size_t>(emotion_index("angry"));
  int faces = 0, held_faces = 0;
  double lowest = 1e9;
  for (const FaceRecord* r : set.by_source("dlib")) {
    if (r->expression != "neutral") continue;
    CAPTURE(r->subject);
    ++faces;
    const Shape& n = r->points;
    const FaceFrame frame = FaceFrame::of(n);
    // The neutral face and every emotion that does not lower the brows come back bit for
    // bit; a smile lowers them a little (0.05 base, the London mean), held back by well
    // under 0.01 base on the lowest-set brows.
    CHECK(limit_brow_descent(n, n) == n);
    for (const char* e : {"sad", "fear", "surprised"}) {
      const Shape s = model->synthesize(n, single(static_cast<std::size_t>(emotion_index(e)), 1.0));
      CHECK(limit_brow_descent(n, s) == s);
    }
    const Shape smile = model->synthesize(n, single(0, 1.0)), held_smile = limit_brow_descent(n, smile);
    for (std::size_t i = 0; i < 10; ++i)
      CHECK(frame.to_normalized(held_smile[i]).y - frame.to_normalized(smile[i]).y < 0.01);
    double previous[10];
    for (int i = 0; i < 10; ++i) previous[i] = frame.to_normalized(n[static_cast<std::size_t>(i)]).y;
    bool held = false;
    for (int step = 1; step <= 20; ++step) {
      const double t = step / 20.0;
      const Shape raw = model->synthesize(n, single(angry, t));
      const Shape limited = limit_brow_descent(n, raw);
      for (std::size_t i = 0; i < raw.size(); ++i) {
        const Vec2 a = frame.to_normalized(raw[i]), b = frame.to_normalized(limited[i]);
        if (i == 0 || i >= 9) {
          CHECK(limited[i] == raw[i]);  // only the brows over the eyes
          continue;
        }
        CHECK(std::abs(a.x - b.x) < 1e-9);  // the inward pull is the model's
        CHECK(b.y >= a.y - 1e-12);          // held up, never pushed down
        held = held || b.y > a.y + 1e-9;
        // Monotone along the slider: the brows keep coming down (1e-9 base: rounding).
        CHECK(b.y <= previous[i] + 1e-9);
        previous[i] = b.y;
        const double c = brow_clearance(n, limited, static_cast<int>(i));
        const double c0 = brow_clearance(n, n, static_cast<int>(i));
        CHECK(c > std::min(kBrowFloor, c0 * kBrowFloor / kBrowKnee));
        lowest = std::min(lowest, c);
      }
    }
    held_faces += held;
  }
  CHECK(faces == 69);
  MESSAGE("angry 0-1: the brow floor holds brows on " << held_faces << " of 69 London faces; lowest clearance "
                                                      << lowest << " base");
  CHECK(held_faces > 0);
  CHECK(lowest > kBrowFloor);
}
