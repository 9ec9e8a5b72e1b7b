// Derived mesh points (derived_points.h): placed from the face frame, moved by a fixed rule
// of the FCPs' motion, the same in both warp modes.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "core/synthetic_face.h"
#include "mien/derived_points.h"
#include "mien/face_frame.h"
#include "mien/mesh.h"
#include "mien/model.h"
#include "mien/schema.h"
#include "mien/smooth_warp.h"
#include "mien/synthesis.h"
#include "test_common.h"

using namespace mien;

namespace {

using mien::test::fcp;

const DerivedPoint& named(const std::vector<DerivedPoint>& all, const std::string& name) {
  const auto it = std::find_if(all.begin(), all.end(), [&](const DerivedPoint& p) { return p.name == name; });
  REQUIRE(it != all.end());
  return *it;
}

/// A similarity transform of a shape: rotate by `angle` about `centre`, scale, shift.
Vec2 similar(Vec2 p, double angle, double scale, Vec2 shift) {
  const Vec2 c{300.0, 300.0};
  const Vec2 d = p - c;
  return c + shift + scale * Vec2{d.x * std::cos(angle) - d.y * std::sin(angle), d.x * std::sin(angle) + d.y * std::cos(angle)};
}

}  // namespace

TEST_CASE("derived points: sixteen, placed at the London template's offsets in the face frame") {
  const Shape neutral = test::neutral_face(600, 600);
  const std::vector<DerivedPoint> d = place_derived_points(neutral);
  REQUIRE(d.size() == 16);
  std::map<std::string, int> kinds;
  for (const DerivedPoint& p : d) ++kinds[p.kind];
  CHECK(kinds["chin"] == 3);
  CHECK(kinds["jaw"] == 2);
  CHECK(kinds["nasolabial"] == 4);
  CHECK(kinds["nose"] == 3);
  CHECK(kinds["cheek"] == 4);
  const FaceFrame frame = FaceFrame::of(neutral);
  const auto offset = [&](const std::string& name, const char* from) {
    return frame.to_normalized(named(d, name).neutral) - frame.to_normalized(neutral[fcp(from)]);
  };
  // The chin tip 1.02 base below the lower lip; the jaw below and outside each corner,
  // mirrored (image-left is -x); the nose base 0.48 above the upper lip's top.
  CHECK(offset("chin", "lip.lower.mid").x == doctest::Approx(0.0).epsilon(1e-12));
  CHECK(offset("chin", "lip.lower.mid").y == doctest::Approx(-1.02));
  CHECK(offset("jaw.L", "mouth.L.corner").x == doctest::Approx(-0.43));
  CHECK(offset("jaw.R", "mouth.R.corner").x == doctest::Approx(0.43));
  CHECK(offset("jaw.R", "mouth.R.corner").y == doctest::Approx(-0.84));
  CHECK(offset("nose.base", "lip.upper.mid").y == doctest::Approx(0.48));
  CHECK(offset("cheek.R", "eye.R.bottom").y == doctest::Approx(-0.735));
  // Anything but FCP30 has none (mien warp's point sets).
  CHECK(place_derived_points(Shape(neutral.begin(), neutral.begin() + 20), Schema::fcp30()).empty());
}

TEST_CASE("derived points: they turn, scale and shift with the face") {
  const Shape neutral = test::neutral_face(600, 600);
  const double angle = 0.35, scale = 1.7;
  const Vec2 shift{-40.0, 25.0};
  Shape turned;
  for (const Vec2& p : neutral) turned.push_back(similar(p, angle, scale, shift));
  const std::vector<DerivedPoint> a = place_derived_points(neutral), b = place_derived_points(turned);
  REQUIRE(a.size() == b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    CAPTURE(a[k].name);
    CHECK(glm::distance(similar(a[k].neutral, angle, scale, shift), b[k].neutral) < 1e-9);
  }
  // ... and so does their motion: the same expression on the turned face.
  Shape open = neutral, open_turned = turned;
  for (const char* name : {"lip.lower.mid", "lip.lower.L", "lip.lower.R", "lip.inner.lower"}) open[fcp(name)].y += 12.0;
  open[fcp("mouth.L.corner")] += Vec2{-6.0, -9.0};
  for (std::size_t i = 0; i < open.size(); ++i) open_turned[i] = similar(open[i], angle, scale, shift);
  const std::vector<Vec2> ma = move_derived_points(a, neutral, open, derived_down_direction(neutral));
  const std::vector<Vec2> mb = move_derived_points(b, turned, open_turned, derived_down_direction(turned));
  for (std::size_t k = 0; k < a.size(); ++k) CHECK(glm::distance(similar(ma[k], angle, scale, shift), mb[k]) < 1e-9);
}

TEST_CASE("derived points: the rule of motion") {
  const Shape neutral = test::neutral_face(600, 600);
  const std::vector<DerivedPoint> d = place_derived_points(neutral);
  const Vec2 down = derived_down_direction(neutral);
  CHECK(glm::distance(down, Vec2{0.0, 1.0}) < 1e-2);  // the mean face is upright (within 0.3 deg)
  // At the neutral face, exactly where they were placed.
  const std::vector<Vec2> still = move_derived_points(d, neutral, neutral, down);
  for (std::size_t k = 0; k < d.size(); ++k) CHECK(still[k] == d[k].neutral);

  const auto motion = [&](const Shape& points, const std::string& name) {
    const std::vector<Vec2> moved = move_derived_points(d, neutral, points, down);
    for (std::size_t k = 0; k < d.size(); ++k)
      if (d[k].name == name) return moved[k] - d[k].neutral;
    FAIL("no derived point " << name);
    return Vec2{};
  };
  // A jaw that drops by 20 px carries the chin 19 px, the jaw's side 12 px; a lower lip
  // pushed up 10 px (AU17) lifts the chin 5 px; the cheeks do not move with the jaw.
  Shape open = neutral;
  for (const char* name : {"lip.lower.mid", "lip.lower.L", "lip.lower.R"}) open[fcp(name)] += 20.0 * down;
  CHECK(glm::distance(motion(open, "chin"), 19.0 * down) < 1e-9);
  CHECK(glm::distance(motion(open, "chin.R"), 18.0 * down) < 1e-9);
  CHECK(glm::distance(motion(open, "jaw.L"), 12.0 * down) < 1e-9);
  CHECK(motion(open, "cheek.L") == Vec2{0.0, 0.0});
  Shape pressed = neutral;
  pressed[fcp("lip.lower.mid")] -= 10.0 * down;
  CHECK(glm::distance(motion(pressed, "chin"), -5.0 * down) < 1e-9);
  // A smile's corner, 10 px up and 6 px out, lifts the cheek by 35% of its rise and takes
  // the nasolabial point beside it half of the way; a corner pulled down (AU15) leaves
  // the cheek where it is but takes the nasolabial region along.
  Shape smile = neutral;
  smile[fcp("mouth.R.corner")] += Vec2{6.0, -10.0};
  CHECK(glm::distance(motion(smile, "cheek.R"), 0.35 * glm::dot(Vec2{6.0, -10.0}, down) * down) < 1e-9);
  CHECK(glm::distance(motion(smile, "nasolabial.R"), Vec2{3.0, -5.0}) < 1e-9);
  CHECK(motion(smile, "cheek.L") == Vec2{0.0, 0.0});  // the other side's corner did not move
  Shape sad = neutral;
  sad[fcp("mouth.L.corner")] += 8.0 * down;
  CHECK(glm::length(motion(sad, "cheek.L")) < 1e-12);
  CHECK(glm::distance(motion(sad, "nasolabial.L"), 4.0 * down) < 1e-9);
  // A raised upper lip (AU10) lifts the nose wing, the nose base and the cheek.
  Shape raised = neutral;
  raised[fcp("lip.upper.L")] -= 10.0 * down;
  raised[fcp("lip.upper.mid")] -= 8.0 * down;
  CHECK(glm::distance(motion(raised, "nose.L"), -3.5 * down) < 1e-9);
  CHECK(glm::distance(motion(raised, "nose.base"), -2.0 * down) < 1e-9);
  CHECK(glm::distance(motion(raised, "cheek.L"), -3.0 * down) < 1e-9);
  // The nose rises only with the upper lip's rise beyond the corners' own (AU10, not a
  // smile's AU12): corners 4 px up and the lip's middle 10 px lift the nose base 0.25 of
  // 6 px; corners rising as much as the lip leave it where it is.
  Shape lifted = neutral;
  lifted[fcp("lip.upper.mid")] -= 10.0 * down;
  lifted[fcp("mouth.L.corner")] -= 4.0 * down;
  lifted[fcp("mouth.R.corner")] -= 4.0 * down;
  CHECK(glm::distance(motion(lifted, "nose.base"), -1.5 * down) < 1e-9);
  Shape smiling = neutral;
  for (const char* name : {"lip.upper.mid", "lip.upper.L", "mouth.L.corner", "mouth.R.corner"}) smiling[fcp(name)] -= 10.0 * down;
  CHECK(glm::length(motion(smiling, "nose.base")) < 1e-12);
  CHECK(glm::distance(motion(smiling, "nose.L"), -1.0 * down) < 1e-9);  // 0.1 of the corner, nothing of the lip
  // Positively homogeneous: twice the FCP motion, twice every derived motion (so the fold
  // limiter's scaling of the FCPs scales them too).
  Shape mixed = neutral, twice = neutral;
  for (std::size_t i = 0; i < neutral.size(); ++i) {
    const Vec2 m{std::sin(1.3 * static_cast<double>(i)) * 7.0, std::cos(0.7 * static_cast<double>(i)) * 9.0};
    if (static_cast<int>(i) == fcp("eye.L.inner") || static_cast<int>(i) == fcp("eye.R.inner")) continue;
    mixed[i] += m;
    twice[i] += 2.0 * m;
  }
  const std::vector<Vec2> once = move_derived_points(d, neutral, mixed, down);
  const std::vector<Vec2> two = move_derived_points(d, neutral, twice, down);
  for (std::size_t k = 0; k < d.size(); ++k)
    CHECK(glm::distance(two[k] - d[k].neutral, 2.0 * (once[k] - d[k].neutral)) < 1e-9);
}

TEST_CASE("derived points: the triangle mode's mesh has them, and both modes move them alike") {
  const int size = 600;
  const Shape neutral = test::neutral_face(size, size);
  const FaceRig tri = build_face_rig(neutral, size, size, {WarpMode::triangles, true, true});
  REQUIRE(tri.derived.size() == 16);
  CHECK(tri.mesh.landmark_count == 30);
  CHECK(tri.mesh.derived_count == 16);
  // 30 FCPs + 16 derived points + 12 ring and 8 border anchors, 8 on the hull: 2 * 66 - 8 - 2.
  CHECK(tri.mesh.triangles.size() == 122);
  for (std::size_t k = 0; k < tri.derived.size(); ++k) CHECK(tri.mesh.vertices[30 + k] == tri.derived[k].neutral);
  // The paper's mesh over the FCPs is still the fold limiter's (90 triangles).
  CHECK(tri.fcp_mesh.derived_count == 0);
  CHECK(tri.fcp_mesh.triangles.size() == 90);
  // Every derived point is a vertex of some triangle, and the lip lines stay edges.
  std::vector<int> used(tri.mesh.vertices.size(), 0);
  const auto has_edge = [&](int a, int b) {
    for (const Triangle& t : tri.mesh.triangles)
      for (int k = 0; k < 3; ++k)
        if ((t[k] == a && t[(k + 1) % 3] == b) || (t[k] == b && t[(k + 1) % 3] == a)) return true;
    return false;
  };
  for (const Triangle& t : tri.mesh.triangles)
    for (int v : t) ++used[static_cast<std::size_t>(v)];
  for (std::size_t k = 30; k < 46; ++k) CHECK(used[k] > 0);
  for (const std::pair<int, int>& e : Schema::fcp30().contour_edges()) CHECK(has_edge(e.first, e.second));
  // The model's surprise (the jaw drops): the triangle mode's chin vertex and the smooth
  // field's chin centre move by the same rule, and no triangle folds in either mode.
  const auto model = load_model(test::assets() / "models" / "additive.json");
  EmotionVector surprised{};
  surprised[4] = 1.0;
  const SynthesizedFace a = synthesize_face(tri, *model, surprised);
  CHECK(a.foldovers.empty());
  const std::size_t chin = 30;  // the first derived point
  REQUIRE(tri.derived[0].name == "chin");
  const Vec2 drop = a.moved[chin] - tri.mesh.vertices[chin];
  const double lip_drop = glm::dot(a.points[fcp("lip.lower.mid")] - tri.neutral[fcp("lip.lower.mid")], tri.down);
  CHECK(lip_drop > 0.3 * glm::distance(neutral[fcp("eye.L.inner")], neutral[fcp("eye.R.inner")]));
  CHECK(glm::distance(drop, 0.95 * lip_drop * tri.down) < 1e-9);
  CHECK(a.derived[0] == a.moved[chin]);
  const FaceRig smooth = build_face_rig(neutral, size, size, {WarpMode::smooth, true});
  const SynthesizedFace b = synthesize_face(smooth, *model, surprised);
  CHECK(b.foldovers.empty());
  CHECK(b.points == a.points);
  CHECK(b.derived == a.derived);
  const std::vector<Vec2> moves = centre_displacements(*smooth.smooth, smooth.neutral, b.points);
  for (std::size_t j = 0; j < smooth.smooth->centres.size(); ++j)
    if (smooth.smooth->centres[j].derived == 0) CHECK(glm::distance(moves[j], drop) < 1e-9);
}
