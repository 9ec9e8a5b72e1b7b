// The smooth warp (smooth_warp.h, WarpMode::smooth): identity at rest, a field that is
// smooth where the paper's mesh has creases, a slit that lets the lips part, a support
// that keeps everything outside the face still, the jaw, fold-overs, errors.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/synthetic_face.h"
#include "mien/error.h"
#include "mien/model.h"
#include "mien/mouth_interior.h"
#include "mien/paths.h"
#include "mien/schema.h"
#include "mien/smooth_warp.h"
#include "mien/synthesis.h"
#include "test_common.h"

using namespace mien;

namespace {

int point(const char* name) { return Schema::fcp30().index_of(name); }

const SmoothWarpRig& smooth(const FaceRig& rig) {
  REQUIRE(rig.smooth);
  return *rig.smooth;
}

/// The displacement drawn by a mesh at p: the moved position of p's triangle's affine
/// map minus p (the piecewise-linear field the warpers draw). nullopt outside the mesh.
std::optional<Vec2> mesh_displacement(const Mesh& mesh, const std::vector<Vec2>& moved, Vec2 p,
                                      const std::vector<int>& candidates) {
  for (int t : candidates) {
    const Triangle& tri = mesh.triangles[static_cast<std::size_t>(t)];
    const Vec2 a = mesh.vertices[static_cast<std::size_t>(tri[0])], b = mesh.vertices[static_cast<std::size_t>(tri[1])];
    const Vec2 c = mesh.vertices[static_cast<std::size_t>(tri[2])];
    const double area = signed_area(a, b, c);
    if (area == 0.0) continue;
    const double l0 = signed_area(p, b, c) / area, l1 = signed_area(a, p, c) / area, l2 = signed_area(a, b, p) / area;
    if (l0 < -1e-12 || l1 < -1e-12 || l2 < -1e-12) continue;
    const Vec2 q = l0 * moved[static_cast<std::size_t>(tri[0])] + l1 * moved[static_cast<std::size_t>(tri[1])] +
                   l2 * moved[static_cast<std::size_t>(tri[2])];
    return q - p;
  }
  return std::nullopt;
}

/// Triangles near p (bounding boxes within `reach`), so the lookups above stay cheap.
std::vector<int> triangles_near(const Mesh& mesh, Vec2 p, double reach) {
  std::vector<int> out;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    double lx = HUGE_VAL, ly = HUGE_VAL, hx = -HUGE_VAL, hy = -HUGE_VAL;
    for (int v : mesh.triangles[t]) {
      const Vec2 q = mesh.vertices[static_cast<std::size_t>(v)];
      lx = std::min(lx, q.x), ly = std::min(ly, q.y), hx = std::max(hx, q.x), hy = std::max(hy, q.y);
    }
    if (p.x >= lx - reach && p.x <= hx + reach && p.y >= ly - reach && p.y <= hy + reach) out.push_back(static_cast<int>(t));
  }
  return out;
}

/// Jacobian of the drawn displacement at p by central differences of step h (px).
std::optional<std::array<double, 4>> mesh_gradient(const Mesh& mesh, const std::vector<Vec2>& moved, Vec2 p, double h) {
  const std::vector<int> near = triangles_near(mesh, p, h + 1.0);
  const auto xp = mesh_displacement(mesh, moved, p + Vec2{h, 0}, near), xm = mesh_displacement(mesh, moved, p - Vec2{h, 0}, near);
  const auto yp = mesh_displacement(mesh, moved, p + Vec2{0, h}, near), ym = mesh_displacement(mesh, moved, p - Vec2{0, h}, near);
  if (!xp || !xm || !yp || !ym) return std::nullopt;
  const Vec2 dx = (*xp - *xm) / (2 * h), dy = (*yp - *ym) / (2 * h);
  return std::array<double, 4>{dx.x, dx.y, dy.x, dy.y};
}

double jump(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  double m = 0.0;
  for (std::size_t k = 0; k < 4; ++k) m = std::max(m, std::abs(a[k] - b[k]));
  return m;
}

/// The interior edges of the paper's mesh (shared by two triangles), as end points,
/// without those whose middle lies within `keep_off` px of the inner lip points.
std::vector<std::pair<Vec2, Vec2>> interior_edges(const Mesh& former, const Shape& neutral, double keep_off) {
  std::map<std::pair<int, int>, int> uses;
  for (const Triangle& t : former.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  std::vector<std::pair<Vec2, Vec2>> out;
  for (const auto& [edge, count] : uses) {
    if (count != 2) continue;
    const Vec2 a = former.vertices[static_cast<std::size_t>(edge.first)];
    const Vec2 b = former.vertices[static_cast<std::size_t>(edge.second)];
    bool near_slit = false;
    for (const char* lip : {"lip.inner.L", "lip.inner.upper", "lip.inner.R", "lip.inner.lower"})
      near_slit |= glm::distance(0.5 * (a + b), neutral[static_cast<std::size_t>(point(lip))]) < keep_off;
    if (!near_slit) out.emplace_back(a, b);
  }
  return out;
}

/// Jacobian of the field itself (smooth_field_at) at p, central differences of step h.
std::array<double, 4> field_gradient(const SmoothWarpRig& rig, const std::vector<Vec2>& moves, Vec2 p, double h) {
  const auto f = [&](Vec2 q) { return smooth_field_at(rig, q, SlitSide::none, moves); };
  const Vec2 dx = (f(p + Vec2{h, 0}) - f(p - Vec2{h, 0})) / (2 * h);
  const Vec2 dy = (f(p + Vec2{0, h}) - f(p - Vec2{0, h})) / (2 * h);
  return {dx.x, dx.y, dy.x, dy.y};
}

}  // namespace

TEST_CASE("smooth warp: all sliders at zero give back the photo bit for bit") {
  const int size = 400;
  const Shape neutral = test::neutral_face(size, size);
  const FaceRig rig = build_face_rig(neutral, size, size, {WarpMode::smooth, true});
  CHECK(rig.mesh.landmark_count == 0);
  CHECK(rig.mesh.triangles.size() > 1500);  // dense: 8 px between vertices on this small face (the 90-triangle mesh is far coarser)
  const SynthesizedFace still = deform_face(rig, rig.neutral);
  CHECK(still.moved == rig.mesh.vertices);
  CHECK(still.foldovers.empty());
  const auto model = load_model(asset_path("models/additive.json"));
  const SynthesizedFace zero = synthesize_face(rig, *model, EmotionVector{});
  CHECK(zero.moved == rig.mesh.vertices);
  const Image photo = test::test_picture(size, size, 3);
  const Image out = render_face(photo, rig, zero);
  CHECK(out.pixels == photo.pixels);
}

TEST_CASE("smooth warp: the default spacing is base/8 within [min(8, base/5), 12] px") {
  CHECK(default_dense_spacing(80.0) == doctest::Approx(10.0));   // a 1024 px photo's face: base/8
  CHECK(default_dense_spacing(200.0) == doctest::Approx(12.0));  // large faces: 12 px at most
  CHECK(default_dense_spacing(48.0) == doctest::Approx(8.0));    // small ones: 8 px, not 6
  CHECK(default_dense_spacing(30.0) == doctest::Approx(6.0));    // tiny ones: base/5
}

TEST_CASE("smooth warp: vertex spacing and the support") {
  const int size = 600;
  const Shape neutral = test::neutral_face(size, size);
  const FaceRig rig = build_face_rig(neutral, size, size, {WarpMode::smooth, true});
  const SmoothWarpRig& s = smooth(rig);
  const double base = glm::distance(neutral[static_cast<std::size_t>(point("eye.L.inner"))],
                                    neutral[static_cast<std::size_t>(point("eye.R.inner"))]);
  CHECK(s.spacing_px == doctest::Approx(default_dense_spacing(base)));
  // Every triangle edge of the grid part is at most a diagonal of one cell.
  double longest = 0.0;
  for (const Triangle& t : rig.mesh.triangles)
    for (int k = 0; k < 3; ++k)
      longest = std::max(longest, glm::distance(rig.mesh.vertices[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])],
                                                rig.mesh.vertices[static_cast<std::size_t>(t[static_cast<std::size_t>((k + 1) % 3)])]));
  CHECK(longest <= 1.5 * std::sqrt(2.0) * s.spacing_px + 1e-9);
  // Centres: 30 FCPs, 8 lid points, the 16 derived points (derived_points.h: 3 chin,
  // 2 jaw, 4 nasolabial, 3 nose, 4 cheek), 24 anchors.
  std::map<std::string, int> kinds;
  for (const FieldCentre& c : s.centres) ++kinds[c.what];
  CHECK(kinds["fcp"] == 30);
  CHECK(kinds["lid"] == 8);
  CHECK(kinds["chin"] == 3);
  CHECK(kinds["jaw"] == 2);
  CHECK(kinds["nasolabial"] == 4);
  CHECK(kinds["nose"] == 3);
  CHECK(kinds["cheek"] == 4);
  CHECK(kinds["anchor"] == 24);
  CHECK(s.derived.size() == 16);
}

TEST_CASE("smooth warp: anchors, everything outside the support and the image border stay put") {
  const int size = 500;
  const Shape neutral = test::neutral_face(size, size);
  const FaceRig rig = build_face_rig(neutral, size, size, {WarpMode::smooth, true});
  const SmoothWarpRig& s = smooth(rig);
  const auto model = load_model(asset_path("models/additive.json"));
  const Shape surprised = model->synthesize(neutral, EmotionVector{0, 0, 0, 0.5, 1.5, 0});
  const SynthesizedFace face = deform_face(rig, surprised);
  REQUIRE(face.largest_move_px > 10.0);
  const std::vector<Vec2> moves = centre_displacements(s, neutral, surprised);
  int still = 0, border = 0;
  for (std::size_t v = 0; v < rig.mesh.vertices.size(); ++v) {
    const Vec2 p = rig.mesh.vertices[v];
    if (s.vertex_row[v] < 0) {
      CHECK(face.moved[v] == p);
      ++still;
    }
    if (p.x == 0.0 || p.y == 0.0 || p.x == size || p.y == size) {
      CHECK(face.moved[v] == p);
      ++border;
    }
  }
  CHECK(still > 0);
  for (const FieldCentre& c : s.centres)
    if (std::string(c.what) == "anchor") CHECK(glm::length(smooth_field_at(s, c.neutral, SlitSide::none, moves)) < 1e-9);
  // The FCPs themselves move as the model says (the field interpolates them), but for
  // the closed inner lips, which share one spline centre and part by the slit's jump
  // (within a tenth of a pixel of their own moves).
  for (std::size_t i = 0; i < neutral.size(); ++i) {
    CAPTURE(i);
    const Vec2 d = smooth_field_at(s, neutral[i], s.centres[i].side, moves);
    const bool inner_lip = static_cast<int>(i) == point("lip.inner.upper") || static_cast<int>(i) == point("lip.inner.lower");
    CHECK(glm::distance(d, surprised[i] - neutral[i]) < (inner_lip ? 0.15 : 1e-6));
  }
  // The photo outside the support is the photo: the image's corners, bit for bit.
  const Image photo = test::test_picture(size, size, 3);
  const Image out = render_face(photo, rig, face);
  for (int y : {0, 1, size - 2, size - 1})
    for (int x : {0, 1, size - 2, size - 1})
      for (int c = 0; c < 3; ++c) CHECK(out.at(x, y, c) == photo.at(x, y, c));
}

TEST_CASE("smooth warp: the lips part as the inner lips do, a closed pair on either side of the slit stays apart") {
  const int size = 600;
  const Shape neutral = test::neutral_face(size, size);  // inner lips 0.2 px apart: closed
  const FaceRig rig = build_face_rig(neutral, size, size, {WarpMode::smooth, true});
  const SmoothWarpRig& s = smooth(rig);
  Shape open = neutral;
  const int up = point("lip.inner.upper"), low = point("lip.inner.lower");
  open[static_cast<std::size_t>(up)].y -= 4.0;
  open[static_cast<std::size_t>(low)].y += 14.0;
  for (const char* name : {"lip.lower.L", "lip.lower.mid", "lip.lower.R"}) open[static_cast<std::size_t>(point(name))].y += 12.0;
  const SynthesizedFace face = deform_face(rig, open);
  CHECK(face.foldovers.empty());
  const std::vector<Vec2> moves = centre_displacements(s, neutral, open);
  // Just above and just below the slit's middle (0.5 px either side): they move apart
  // by the inner lips' opening (18 px), within a pixel.
  const Vec2 middle = 0.5 * (neutral[static_cast<std::size_t>(up)] + neutral[static_cast<std::size_t>(low)]);
  const Vec2 above = smooth_field_at(s, middle - Vec2{0, 0.5}, SlitSide::none, moves);
  const Vec2 below = smooth_field_at(s, middle + Vec2{0, 0.5}, SlitSide::none, moves);
  CHECK(below.y - above.y == doctest::Approx(18.0).epsilon(0.06));
  CHECK(above.y == doctest::Approx(-4.0).epsilon(0.1));
  // The mesh does the same: the slit's copies at the middle are 18 px apart.
  const std::size_t mid = s.slit_upper.size() / 2;
  const Vec2 u = face.moved[static_cast<std::size_t>(s.slit_upper[mid])];
  const Vec2 l = face.moved[static_cast<std::size_t>(s.slit_lower[mid])];
  CHECK(l.y - u.y == doctest::Approx(18.0).epsilon(0.06));
  CHECK(s.slit_upper.front() == s.slit_lower.front());  // the corners are shared
  CHECK(s.slit_upper.back() == s.slit_lower.back());
  // The mouth layer's opening (inner_lip_opening) follows the warp's lips: its lower
  // chain is the slit's lower copies as moved, its upper chain ends on the corners.
  const LipOpening lips = inner_lip_opening(rig, open);
  REQUIRE(lips.lower.size() == s.slit_lower.size());
  REQUIRE(lips.upper.size() == s.slit_upper.size());
  for (std::size_t q = 0; q < lips.lower.size(); ++q)
    CHECK(glm::distance(lips.lower[q], face.moved[static_cast<std::size_t>(s.slit_lower[q])]) < 1e-4);
  CHECK(lips.upper.front() == lips.lower.front());
  CHECK(lips.upper.back() == lips.lower.back());
  CHECK(glm::distance(lips.upper[mid], u) < 0.5);  // the upper inner lip line, at the slit's middle
  const std::vector<Vec2> opening = lips.polygon();
  double area = 0.0;
  for (std::size_t k = 0; k < opening.size(); ++k) {
    const Vec2 a = opening[k], b = opening[(k + 1) % opening.size()];
    area += a.x * b.y - b.x * a.y;
  }
  const double width = glm::distance(neutral[static_cast<std::size_t>(point("lip.inner.L"))],
                                     neutral[static_cast<std::size_t>(point("lip.inner.R"))]);
  // A lens 18 px high over the mouth's width: between a triangle's and a rectangle's area.
  CHECK(std::abs(area) / 2 > 0.5 * width * 18.0);
  CHECK(std::abs(area) / 2 < 1.0 * width * 18.0);
  // At rest the closed mouth's opening has no area.
  const LipOpening rest = inner_lip_opening(rig, neutral);
  double rest_area = 0.0;
  const std::vector<Vec2> rest_polygon = rest.polygon();
  for (std::size_t k = 0; k < rest_polygon.size(); ++k) {
    const Vec2 a = rest_polygon[k], b = rest_polygon[(k + 1) % rest_polygon.size()];
    rest_area += a.x * b.y - b.x * a.y;
  }
  CHECK(std::abs(rest_area) / 2 < 0.05 * width * 18.0);
}

TEST_CASE("smooth warp: no gradient jump across the paper's triangle edges, where the triangle warp has creases") {
  // For every interior edge of the paper's 90-triangle mesh (but those within 0.3 base
  // of the inner lips, where the slit is meant to jump), the displacement's Jacobian
  // is measured by central differences on both sides of the edge's middle, and the
  // largest entry of their difference is the edge's gradient jump:
  //  - the triangle warp, 1 px either side (steps 0.5 px): its crease, exactly;
  //  - the smooth field itself (smooth_field_at), 0.5 px either side (steps 0.25 px):
  //    a smooth field's jump over 1 px is its curvature times 1 px, no more;
  //  - the dense mesh as drawn, one vertex spacing either side (steps of one spacing),
  //    against the field itself measured the same way: the mesh adds no crease where
  //    the paper's edges were (it has its own tiny ones everywhere, curvature times
  //    the spacing).
  const int size = 600;
  const Shape neutral = test::neutral_face(size, size);
  const auto model = load_model(asset_path("models/additive.json"));
  const FaceRig paper = build_face_rig(neutral, size, size, {WarpMode::triangles, true});
  const FaceRig rig = build_face_rig(neutral, size, size, {WarpMode::smooth, true});
  const SmoothWarpRig& s = smooth(rig);
  const double spacing = s.spacing_px;
  const double base = glm::distance(neutral[static_cast<std::size_t>(point("eye.L.inner"))],
                                    neutral[static_cast<std::size_t>(point("eye.R.inner"))]);
  const auto edges = interior_edges(paper.mesh, neutral, 0.3 * base);
  REQUIRE(edges.size() >= 60);
  for (const EmotionVector& e : {EmotionVector{0, 0, 0, 0, 1, 0}, EmotionVector{0, 0, 0, 1, 0, 0},
                                 EmotionVector{1, 0, 0, 0, 0, 0}}) {
    CAPTURE(format_emotion(e));
    const Shape points = model->synthesize(neutral, e);
    const SynthesizedFace triangles = deform_face(paper, points);
    const SynthesizedFace dense = deform_face(rig, points);
    CHECK(dense.foldovers.empty());
    const std::vector<Vec2> moves = centre_displacements(s, neutral, points);
    double crease = 0.0, field = 0.0, drawn = 0.0, excess = -HUGE_VAL;
    for (const auto& [a, b] : edges) {
      const Vec2 mid = 0.5 * (a + b), n = glm::normalize(Vec2{a.y - b.y, b.x - a.x});
      const auto across = [&](auto gradient, double offset) { return jump(gradient(mid + offset * n), gradient(mid - offset * n)); };
      const auto paper_gradient = [&](Vec2 p) { return *mesh_gradient(paper.mesh, triangles.moved, p, 0.5); };
      const auto dense_gradient = [&](Vec2 p) {
        return mesh_gradient(rig.mesh, dense.moved, p, spacing).value_or(std::array<double, 4>{0, 0, 0, 0});
      };
      const auto field_gradient_fine = [&](Vec2 p) { return field_gradient(s, moves, p, 0.25); };
      const auto field_gradient_coarse = [&](Vec2 p) { return field_gradient(s, moves, p, spacing); };
      const double drawn_jump = across(dense_gradient, spacing);
      crease = std::max(crease, across(paper_gradient, 1.0));
      field = std::max(field, across(field_gradient_fine, 0.5));
      drawn = std::max(drawn, drawn_jump);
      excess = std::max(excess, drawn_jump - across(field_gradient_coarse, spacing));
    }
    MESSAGE(format_emotion(e) << ": largest gradient jump across the paper's " << edges.size()
                              << " interior edges: triangle warp " << crease << "; smooth field over 1 px " << field
                              << "; dense mesh over 2 spacings " << drawn << ", at most " << excess
                              << " more than the field over the same distance");
    CHECK(crease > 0.3);          // the creases are there in the triangle warp (0.40-0.73 measured) ...
    // ... not in the field: its jump over 1 px is its curvature times 1 px, which grows
    // with the motion it carries (happy 0.029, surprised 0.033, fear 0.046 since fear's
    // mouth stretches and turns down 0.57 base at 1: 18 times under the crease there) ...
    CHECK(field < 0.05);
    CHECK(excess < 0.05);         // ... nor added by the dense mesh drawing it (0.009-0.031)
  }
}

TEST_CASE("smooth warp: a dropping jaw carries the chin") {
  const int size = 600;
  const Shape neutral = test::neutral_face(size, size);
  const FaceRig rig = build_face_rig(neutral, size, size, {WarpMode::smooth, true});
  const SmoothWarpRig& s = smooth(rig);
  Shape open = neutral;
  for (const char* name : {"lip.lower.L", "lip.lower.mid", "lip.lower.R", "lip.inner.lower"})
    open[static_cast<std::size_t>(point(name))].y += 20.0;
  const std::vector<Vec2> moves = centre_displacements(s, neutral, open);
  int chins = 0;
  for (std::size_t j = 0; j < s.centres.size(); ++j)
    if (std::string(s.centres[j].what) == "chin") {
      // The derived rule: 90-95% of the lower lip's 20 px, along the face's down direction
      // (the derived point's own motion, as the triangle mode moves it).
      const double along = glm::dot(moves[j], s.down);
      CHECK(along > 0.9 * 20.0 * s.down.y - 1e-9);
      CHECK(along < 0.95 * 20.0 * s.down.y + 1e-9);
      CHECK(glm::length(moves[j] - along * s.down) < 1e-9);
      const DerivedPoint& d = s.derived[static_cast<std::size_t>(s.centres[j].derived)];
      CHECK(glm::distance(s.centres[j].neutral, d.neutral) == 0.0);
      ++chins;
    }
  CHECK(chins == 3);
  // The field at the chin's centre is its motion (the spline interpolates its centres).
  for (std::size_t j = 0; j < s.centres.size(); ++j)
    if (std::string(s.centres[j].what) == "chin") {
      const Vec2 f = smooth_field_at(s, s.centres[j].neutral, SlitSide::none, moves);
      CHECK(glm::distance(f, moves[j]) < 1e-6);
    }
  // A lower lip pressed up (AU17) lifts the chin by half as much; the cheeks stay.
  Shape pressed = neutral;
  pressed[static_cast<std::size_t>(point("lip.lower.mid"))].y -= 5.0;
  const std::vector<Vec2> still = centre_displacements(s, neutral, pressed);
  for (std::size_t j = 0; j < s.centres.size(); ++j) {
    const std::string what = s.centres[j].what;
    if (s.centres[j].derived >= 0 && s.derived[static_cast<std::size_t>(s.centres[j].derived)].name == "chin")
      CHECK(glm::distance(still[j], 0.5 * glm::dot(Vec2{0.0, -5.0}, s.down) * s.down) < 1e-9);
    if (what == "cheek" || what == "jaw") CHECK(still[j] == Vec2{0, 0});
  }
}

TEST_CASE("smooth warp: fold-overs are reported, lips that cross included") {
  const int size = 500;
  const Shape neutral = test::neutral_face(size, size);
  const FaceRig rig = build_face_rig(neutral, size, size, {WarpMode::smooth, true});
  // The lower inner lip pulled far above the upper one: the strip turns over.
  Shape crossed = neutral;
  crossed[static_cast<std::size_t>(point("lip.inner.lower"))].y -= 10.0;
  const SynthesizedFace lips = deform_face(rig, crossed);
  REQUIRE_FALSE(lips.foldovers.empty());
  const auto& strip = smooth(rig).strip_triangles;
  CHECK(std::any_of(lips.foldovers.begin(), lips.foldovers.end(),
                    [&](int t) { return std::find(strip.begin(), strip.end(), t) != strip.end(); }));
  // A brow dragged through the eye folds the skin between them.
  Shape dragged = neutral;
  dragged[static_cast<std::size_t>(point("brow.L.mid"))].y += 60.0;
  CHECK_FALSE(deform_face(rig, dragged).foldovers.empty());
}

TEST_CASE("smooth warp: faces it cannot cut are refused with the reason") {
  const Shape neutral = test::neutral_face(400, 400);
  CHECK_THROWS_WITH_AS(build_face_rig(Shape(neutral.begin(), neutral.begin() + 29), 400, 400, {WarpMode::smooth, true}),
                       doctest::Contains("FCP30"), DataError);
  Shape swapped = neutral;
  std::swap(swapped[static_cast<std::size_t>(point("lip.inner.L"))], swapped[static_cast<std::size_t>(point("lip.inner.R"))]);
  CHECK_THROWS_WITH_AS(build_face_rig(swapped, 400, 400, {WarpMode::smooth, true}),
                       doctest::Contains("inner lip corners"), DataError);
}

TEST_CASE("smooth warp: a face rotated and scaled gets the same field, rotated and scaled") {
  const Shape neutral = test::neutral_face(400, 400);
  const double angle = 0.2, scale = 1.5;
  const Vec2 centre{200, 200}, to{350, 320};
  const auto move = [&](Vec2 p) {
    const Vec2 d = p - centre;
    return to + scale * Vec2{std::cos(angle) * d.x - std::sin(angle) * d.y, std::sin(angle) * d.x + std::cos(angle) * d.y};
  };
  Shape turned;
  for (Vec2 p : neutral) turned.push_back(move(p));
  Shape open = neutral, open_turned;
  open[static_cast<std::size_t>(point("lip.lower.mid"))].y += 6.0;
  open[static_cast<std::size_t>(point("brow.L.mid"))].y -= 4.0;
  for (Vec2 p : open) open_turned.push_back(move(p));
  const FaceRig a = build_face_rig(neutral, 400, 400, {WarpMode::smooth, true});
  const FaceRig b = build_face_rig(turned, 700, 700, {WarpMode::smooth, true});
  const auto ma = centre_displacements(smooth(a), neutral, open);
  const auto mb = centre_displacements(smooth(b), turned, open_turned);
  for (Vec2 p : {Vec2{200, 250}, Vec2{180, 300}, Vec2{230, 180}}) {
    const Vec2 da = smooth_field_at(smooth(a), p, SlitSide::none, ma);
    const Vec2 db = smooth_field_at(smooth(b), move(p), SlitSide::none, mb);
    const Vec2 expected = move(p + da) - move(p);
    CHECK(glm::distance(db, expected) < 1e-6 * scale * 10);
  }
}

