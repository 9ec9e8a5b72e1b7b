// The face frame (paper section 2.1) and its inverse (eqs. 5-8): round trips,
// invariance under similarity transforms, the sign of theta, and degenerate input.
#include <cmath>
#include <limits>
#include <random>

#include "mien/error.h"
#include "mien/face_frame.h"
#include "mien/face_set.h"
#include "test_common.h"

using mien::FaceFrame;
using mien::Shape;
using mien::Vec2;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double deg(double d) { return d * kPi / 180.0; }

/// A similarity transform in pixel space that rotates by `angle` counter-clockwise *as
/// seen on screen* (y down), scales by `scale` about the pixel origin, then moves by `shift`.
struct Similarity {
  double angle = 0, scale = 1;
  Vec2 shift{0, 0};
  Vec2 operator()(Vec2 p) const {
    const double c = std::cos(angle), s = std::sin(angle);
    // Counter-clockwise on screen: (1, 0) goes to (cos a, -sin a), i.e. upwards.
    return shift + scale * Vec2(c * p.x + s * p.y, -s * p.x + c * p.y);
  }
  Shape operator()(const Shape& shape) const {
    Shape out;
    for (Vec2 p : shape) out.push_back((*this)(p));
    return out;
  }
};

/// A plausible face: FCP30 points jittered around a fixed layout, so the frame points
/// (12, 14) are always well apart.
Shape random_face(std::mt19937& rng) {
  std::uniform_real_distribution<double> jitter(-4.0, 4.0);
  Shape s;
  for (int i = 0; i < 30; ++i) s.emplace_back(200.0 + 7.0 * (i % 10) * 4 + jitter(rng), 150.0 + 25.0 * (i / 10) + jitter(rng));
  s[12] = {230.0 + jitter(rng), 180.0 + jitter(rng)};
  s[14] = {270.0 + jitter(rng), 180.0 + jitter(rng)};
  return s;
}

Similarity random_similarity(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-kPi, kPi), scale(0.2, 5.0), shift(-500.0, 500.0);
  return {angle(rng), scale(rng), {shift(rng), shift(rng)}};
}

double max_distance(const Shape& a, const Shape& b) {
  REQUIRE(a.size() == b.size());
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, glm::distance(a[i], b[i]));
  return m;
}

}  // namespace

TEST_CASE("face frame: normalization round trip to 1e-9 (random shapes, random frames)") {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> coord(-2000.0, 2000.0), base(0.5, 800.0), theta(-kPi, kPi);
  for (int trial = 0; trial < 200; ++trial) {
    // A random frame given directly...
    const FaceFrame frame{{coord(rng), coord(rng)}, base(rng), theta(rng)};
    Shape pixels;
    for (int i = 0; i < 30; ++i) pixels.emplace_back(coord(rng), coord(rng));
    CHECK(max_distance(frame.from_normalized(frame.to_normalized(pixels)), pixels) < 1e-9);
    // ... and normalized -> pixels -> normalized.
    Shape normalized;
    for (int i = 0; i < 30; ++i) normalized.emplace_back(coord(rng) / 500.0, coord(rng) / 500.0);
    CHECK(max_distance(frame.to_normalized(frame.from_normalized(normalized)), normalized) < 1e-9);
    // ... and the frame of a random shape.
    const FaceFrame own = FaceFrame::of(pixels);
    CHECK(max_distance(own.from_normalized(own.to_normalized(pixels)), pixels) < 1e-9);
  }
}

TEST_CASE("face frame: the frame points land at (-0.5, 1) and (0.5, 1), the origin below the eyes") {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const Shape s = random_similarity(rng)(random_face(rng));
    const FaceFrame f = FaceFrame::of(s);
    CHECK(f.base == doctest::Approx(glm::distance(s[12], s[14])).epsilon(1e-12));
    const Vec2 l = f.to_normalized(s[12]), r = f.to_normalized(s[14]);
    CHECK(l.x == doctest::Approx(-0.5).epsilon(1e-12));
    CHECK(l.y == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(r.x == doctest::Approx(0.5).epsilon(1e-12));
    CHECK(r.y == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(glm::length(f.to_normalized(f.origin)) < 1e-12);
    CHECK(glm::distance(f.origin, 0.5 * (s[12] + s[14])) == doctest::Approx(f.base).epsilon(1e-12));
  }
}

TEST_CASE("face frame: theta is positive for a face turned counter-clockwise on screen (y-up convention)") {
  // Upright: inner eye corners level, 40 px apart. The origin is one base straight *down*
  // the picture (larger pixel y) from their midpoint.
  const Shape upright = [] {
    Shape s(30, Vec2(0, 0));
    s[12] = {80, 100};
    s[14] = {120, 100};
    s[24] = {100, 160};  // lower lip, below the eyes on screen
    return s;
  }();
  const FaceFrame f0 = FaceFrame::of(upright);
  CHECK(f0.theta == 0.0);
  CHECK(f0.base == 40.0);
  CHECK(f0.origin.x == doctest::Approx(100.0));
  CHECK(f0.origin.y == doctest::Approx(140.0));
  // Below the eyes on screen = lower normalized y (y up along the face).
  CHECK(f0.to_normalized(upright[24]).y == doctest::Approx(-0.5));
  CHECK(f0.to_normalized(upright[24]).x == doctest::Approx(0.0));

  // Explicitly rotated by +10 deg counter-clockwise on screen about the midpoint: the
  // image-right eye corner goes *up* (smaller pixel y), the mouth swings to the right.
  const double a = deg(10.0);
  Shape turned = upright;
  turned[12] = {100 - 20 * std::cos(a), 100 + 20 * std::sin(a)};
  turned[14] = {100 + 20 * std::cos(a), 100 - 20 * std::sin(a)};
  turned[24] = {100 + 60 * std::sin(a), 100 + 60 * std::cos(a)};
  CHECK(turned[14].y < turned[12].y);
  const FaceFrame f = FaceFrame::of(turned);
  CHECK(f.theta == doctest::Approx(deg(10.0)).epsilon(1e-12));
  CHECK(f.base == doctest::Approx(40.0));
  // The origin follows the face's own down axis: to the right of and below the midpoint.
  CHECK(f.origin.x == doctest::Approx(100 + 40 * std::sin(a)));
  CHECK(f.origin.y == doctest::Approx(100 + 40 * std::cos(a)));
  // Hence the mouth keeps its normalized position.
  CHECK(f.to_normalized(turned[24]).x == doctest::Approx(0.0));
  CHECK(f.to_normalized(turned[24]).y == doctest::Approx(-0.5));

  // The same rotation through the helper agrees (and gives -10 deg the other way).
  const Similarity ccw{a, 1.0, {0, 0}}, cw{-a, 1.0, {0, 0}};
  CHECK(FaceFrame::of(ccw(upright)).theta == doctest::Approx(a).epsilon(1e-12));
  CHECK(FaceFrame::of(cw(upright)).theta == doctest::Approx(-a).epsilon(1e-12));
}

TEST_CASE("face frame: similarity transforms leave normalized coordinates unchanged to 1e-9") {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 200; ++trial) {
    const Shape face = random_face(rng);
    const Similarity t = random_similarity(rng);
    const Shape moved = t(face);
    const FaceFrame f = FaceFrame::of(face), g = FaceFrame::of(moved);
    CHECK(max_distance(f.to_normalized(face), g.to_normalized(moved)) < 1e-9);
    CHECK(g.base == doctest::Approx(t.scale * f.base).epsilon(1e-12));
    // theta turns with the face (mod 2 pi).
    const double turned = std::remainder(g.theta - f.theta - t.angle, 2 * kPi);
    CHECK(std::abs(turned) < 1e-9);
  }
}

TEST_CASE("face frame: displacements are frame-free, applying one commutes with a similarity") {
  std::mt19937 rng(2024);
  std::normal_distribution<double> small(0.0, 0.05);
  for (int trial = 0; trial < 100; ++trial) {
    const Shape neutral = random_face(rng);
    std::vector<double> d(60);
    for (double& v : d) v = small(rng);
    const Shape expressive = mien::apply_normalized_displacement(neutral, d);
    // The displacement comes back (it was applied in the neutral frame, and the
    // expressive frame differs only where d moves points 12 and 14).
    const Similarity t = random_similarity(rng);
    const Shape moved_expressive = mien::apply_normalized_displacement(t(neutral), d);
    CHECK(max_distance(moved_expressive, t(expressive)) < 1e-9);

    // Measuring a displacement: each face in its own frame, so the two photos may be
    // taken at different sizes, positions and angles.
    const Shape other = random_face(rng);
    const auto reference = mien::normalized_displacement(neutral, other);
    const auto moved = mien::normalized_displacement(t(neutral), random_similarity(rng)(other));
    REQUIRE(moved.size() == 60);
    double worst = 0;
    for (std::size_t i = 0; i < 60; ++i) worst = std::max(worst, std::abs(moved[i] - reference[i]));
    CHECK(worst < 1e-9);
  }
}

TEST_CASE("face frame: a zero displacement gives back the neutral face, flatten/unflatten invert") {
  std::mt19937 rng(5);
  const Shape neutral = Similarity{deg(33), 2.5, {40, -10}}(random_face(rng));
  CHECK(max_distance(mien::apply_normalized_displacement(neutral, std::vector<double>(60, 0.0)), neutral) < 1e-9);
  const auto flat = mien::flatten(neutral);
  REQUIRE(flat.size() == 60);
  CHECK(flat[2 * 7] == neutral[7].x);
  CHECK(flat[2 * 7 + 1] == neutral[7].y);
  CHECK(mien::unflatten(flat) == neutral);
}

TEST_CASE("face frame: degenerate and non-finite input is a DataError") {
  Shape s(30, Vec2(10, 10));
  s[14] = {10, 10};  // coincident inner eye corners
  CHECK_THROWS_WITH_AS(FaceFrame::of(s), doctest::Contains("coincide"), mien::DataError);
  s[14] = {10 + 1e-7, 10};
  CHECK_THROWS_AS(FaceFrame::of(s), mien::DataError);
  s[14] = {50, 10};
  CHECK_NOTHROW(FaceFrame::of(s));
  s[3].y = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH_AS(FaceFrame::of(s), doctest::Contains("point 3"), mien::DataError);
  s[3].y = 10;
  s[12].x = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH_AS(FaceFrame::of(s), doctest::Contains("non-finite"), mien::DataError);
  s[12].x = 10;
  CHECK_THROWS_AS(FaceFrame::of(Shape(10, Vec2(1, 2))), mien::DataError);  // no points 12 and 14
  CHECK_THROWS_AS(mien::normalized_displacement(s, Shape(29, Vec2(0, 0))), mien::DataError);
  CHECK_THROWS_AS(mien::apply_normalized_displacement(s, std::vector<double>(59, 0.0)), mien::DataError);
  std::vector<double> nan_displacement(60, 0.0);
  nan_displacement[5] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(mien::apply_normalized_displacement(s, nan_displacement), mien::DataError);
}

TEST_CASE("face frame: the four lisa photos agree once normalized, not in pixels") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const auto set = mien::FaceSet::load(*data / "lisa");
  const auto faces = set.by_source("dlib");
  REQUIRE(faces.size() == 4);
  std::vector<Shape> normalized;
  std::vector<FaceFrame> frames;
  for (const auto* r : faces) {
    frames.push_back(FaceFrame::of(r->points));
    normalized.push_back(frames.back().to_normalized(r->points));
  }
  // lisa3 is the visibly tilted photo (image-right eye higher): theta about +21 deg.
  CHECK(faces[2]->subject == "lisa3");
  CHECK(frames[2].theta == doctest::Approx(deg(20.8)).epsilon(0.01));
  for (std::size_t k : {0u, 1u, 3u}) CHECK(std::abs(frames[k].theta) < deg(3.0));

  // Per-point distance of each photo to the mean of the four, in base units.
  // Measured: mean 0.026-0.068, max 0.144 (dlib's own jitter and a slightly different
  // expression per photo). In pixels, divided by the same photo's base, the raw shapes
  // are 0.8-1.4 base apart on average: normalization removes more than 10x.
  Shape mean(30, Vec2(0, 0));
  for (const Shape& n : normalized)
    for (std::size_t i = 0; i < 30; ++i) mean[i] += n[i] / 4.0;
  for (std::size_t k = 0; k < 4; ++k) {
    double sum = 0, worst = 0;
    for (std::size_t i = 0; i < 30; ++i) {
      const double d = glm::distance(normalized[k][i], mean[i]);
      sum += d;
      worst = std::max(worst, d);
    }
    INFO(faces[k]->subject);
    CHECK(sum / 30 < 0.07);
    CHECK(worst < 0.15);
  }
  for (std::size_t a = 0; a < 4; ++a)
    for (std::size_t b = a + 1; b < 4; ++b) {
      double raw = 0, norm = 0;
      for (std::size_t i = 0; i < 30; ++i) {
        raw += glm::distance(faces[a]->points[i], faces[b]->points[i]) / 30;
        norm += glm::distance(normalized[a][i], normalized[b][i]) / 30;
      }
      const double raw_in_base = raw / (0.5 * (frames[a].base + frames[b].base));
      INFO(faces[a]->subject, " vs ", faces[b]->subject, ": raw ", raw_in_base, " base, normalized ", norm);
      CHECK(raw_in_base > 0.7);
      CHECK(norm < 0.11);
      CHECK(raw_in_base > 6 * norm);
    }
}
