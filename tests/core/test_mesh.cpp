// Delaunay triangulation, face and point meshes, triangle files.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>

#include "mien/error.h"
#include "mien/mesh.h"
#include "test_common.h"
#include "core/synthetic_face.h"

namespace {

using mien::Triangle;
using mien::Vec2;

double total_area(const std::vector<Vec2>& v, const std::vector<Triangle>& tris) {
  double sum = 0;
  for (const Triangle& t : tris) sum += mien::signed_area(v[t[0]], v[t[1]], v[t[2]]);
  return sum;
}

/// Number of points on the convex hull's boundary (collinear ones included), by
/// Andrew's monotone chain.
std::size_t hull_boundary_count(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  const auto cross = [](Vec2 o, Vec2 a, Vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); };
  std::vector<Vec2> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t start = hull.size();
    for (const Vec2& q : p) {
      while (hull.size() >= start + 2 && cross(hull[hull.size() - 2], hull.back(), q) < 0) hull.pop_back();
      hull.push_back(q);
    }
    hull.pop_back();
    std::reverse(p.begin(), p.end());
  }
  return hull.size();
}

/// Every triangle counter-clockwise, and no point strictly inside any circumcircle
/// (relative tolerance for the rounding of the circumcentre).
void check_delaunay(const std::vector<Vec2>& v, const std::vector<Triangle>& tris) {
  int clockwise = 0, violations = 0;
  for (const Triangle& t : tris) {
    const Vec2 a = v[t[0]], b = v[t[1]], c = v[t[2]];
    if (mien::signed_area(a, b, c) <= 0) ++clockwise;
    const double d = 2 * (a.x * (b.y - c.y) + b.x * (c.y - a.y) + c.x * (a.y - b.y));
    const double a2 = a.x * a.x + a.y * a.y, b2 = b.x * b.x + b.y * b.y, c2 = c.x * c.x + c.y * c.y;
    const Vec2 centre{(a2 * (b.y - c.y) + b2 * (c.y - a.y) + c2 * (a.y - b.y)) / d,
                      (a2 * (c.x - b.x) + b2 * (a.x - c.x) + c2 * (b.x - a.x)) / d};
    const double r = std::hypot(a.x - centre.x, a.y - centre.y);
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (int(k) == t[0] || int(k) == t[1] || int(k) == t[2]) continue;
      if (std::hypot(v[k].x - centre.x, v[k].y - centre.y) < r * (1 - 1e-9)) ++violations;
    }
  }
  CHECK(clockwise == 0);
  CHECK(violations == 0);
}

std::string write_temp_text(const std::string& name, const std::string& text) {
  static const auto dir = mien::test::temp_dir("mesh");
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string triangles_error(const std::string& path, std::size_t vertex_count) {
  try {
    mien::read_triangles(path, vertex_count);
  } catch (const mien::FileError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("mesh: Delaunay triangulation of random point sets") {
  for (unsigned seed : {1u, 2u, 3u, 4u}) {
    for (int n : {3, 10, 60, 200}) {
      CAPTURE(seed);
      CAPTURE(n);
      std::mt19937 rng(seed);
      std::uniform_real_distribution<double> coord(0.0, 500.0);
      std::vector<Vec2> v;
      for (int k = 0; k < n; ++k) v.push_back({coord(rng), coord(rng)});
      const auto tris = mien::delaunay_triangulation(v);
      check_delaunay(v, tris);
      CHECK(tris.size() == 2 * v.size() - hull_boundary_count(v) - 2);
      std::set<int> used;
      for (const Triangle& t : tris) used.insert(t.begin(), t.end());
      CHECK(used.size() == v.size());
    }
  }
}

TEST_CASE("mesh: Delaunay with collinear border anchors and cocircular lattices") {
  SUBCASE("points inside a rectangle with many points on each side") {
    std::vector<Vec2> v;
    for (int k = 0; k <= 10; ++k) {
      v.push_back({k * 64.0, 0.0});
      v.push_back({k * 64.0, 480.0});
    }
    for (int k = 1; k < 10; ++k) {
      v.push_back({0.0, k * 48.0});
      v.push_back({640.0, k * 48.0});
    }
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> x(1.0, 639.0), y(1.0, 479.0);
    for (int k = 0; k < 70; ++k) v.push_back({x(rng), y(rng)});
    // Shuffled so the border points do not arrive first.
    std::shuffle(v.begin(), v.end(), rng);
    const auto tris = mien::delaunay_triangulation(v);
    check_delaunay(v, tris);
    CHECK(tris.size() == 2 * v.size() - 40 - 2);
    CHECK(total_area(v, tris) == doctest::Approx(640.0 * 480.0).epsilon(1e-12));
  }
  SUBCASE("an integer lattice: every square's four corners are cocircular") {
    std::vector<Vec2> v;
    for (int j = 0; j < 9; ++j)
      for (int i = 0; i < 12; ++i) v.push_back({i * 5.0, j * 5.0});
    const auto tris = mien::delaunay_triangulation(v);
    check_delaunay(v, tris);
    CHECK(tris.size() == 2 * 11 * 8);
    CHECK(total_area(v, tris) == doctest::Approx(55.0 * 40.0));
  }
  SUBCASE("the first three points collinear") {
    const std::vector<Vec2> v = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {1, 1}, {2, -1}};
    const auto tris = mien::delaunay_triangulation(v);
    check_delaunay(v, tris);
    CHECK(tris.size() == 2 * 6 - 4 - 2);  // (1,0) and (2,0) lie inside the hull
  }
}

TEST_CASE("mesh: Delaunay refuses what it cannot triangulate") {
  CHECK_THROWS_WITH_AS(mien::delaunay_triangulation({{0, 0}, {1, 1}, {2, 0}, {1, 1}}),
                       doctest::Contains("points 1 and 3 coincide"), mien::DataError);
  CHECK_THROWS_WITH_AS(mien::delaunay_triangulation({{0, 0}, {1, 1}, {2, 2}, {3, 3}}),
                       doctest::Contains("collinear"), mien::DataError);
  CHECK_THROWS_AS(mien::delaunay_triangulation({{0, 0}, {1, 1}}), mien::DataError);
  CHECK_THROWS_WITH_AS(mien::delaunay_triangulation({{0, 0}, {1, NAN}, {2, 0}}),
                       doctest::Contains("point 1 has a non-finite"), mien::DataError);
}

TEST_CASE("mesh: the FCP30 face mesh") {
  const int w = 512, h = 640;
  const auto face = mien::test::neutral_face(w, h);
  const mien::Mesh mesh = mien::build_face_mesh(face, w, h);
  CHECK(mesh.landmark_count == 30);
  REQUIRE(mesh.vertices.size() == 30 + mien::kFaceRingAnchors + 8);
  CHECK(mesh.triangles.size() == 90);
  for (std::size_t i = 0; i < 30; ++i) CHECK(mesh.vertices[i] == face[i]);
  check_delaunay(mesh.vertices, mesh.triangles);
  CHECK(total_area(mesh.vertices, mesh.triangles) == doctest::Approx(double(w) * h).epsilon(1e-12));
  // The ring lies outside the landmarks' bounding box and inside the image.
  for (std::size_t k = 30; k < 30 + mien::kFaceRingAnchors; ++k) {
    const Vec2 p = mesh.vertices[k];
    CHECK(p.x > 0);
    CHECK(p.y > 0);
    CHECK(p.x < w);
    CHECK(p.y < h);
    const bool outside_box = p.x < 0.3603 * w || p.x > 0.6396 * w || p.y < 0.3817 * h || p.y > 0.6219 * h;
    CHECK(outside_box);
  }
  // No landmark touches an image-border anchor: the deformation stays on the face.
  for (const Triangle& t : mesh.triangles) {
    const bool has_landmark = t[0] < 30 || t[1] < 30 || t[2] < 30;
    const bool has_border = t[0] >= 42 || t[1] >= 42 || t[2] >= 42;
    CHECK_FALSE((has_landmark && has_border));
  }
  const auto moved = mien::moved_vertices(mesh, mien::test::smiling_face(w, h));
  CHECK(moved[18] == mien::test::smiling_face(w, h)[18]);
  CHECK(std::equal(moved.begin() + 30, moved.end(), mesh.vertices.begin() + 30));
}

TEST_CASE("mesh: a closed mouth (coincident inner-lip points) still triangulates") {
  const int w = 675, h = 675;
  auto face = mien::test::neutral_face(w, h);
  face[29] = face[27];
  const mien::Mesh mesh = mien::build_face_mesh(face, w, h);
  CHECK(mesh.triangles.size() == 90);
  CHECK(mesh.vertices[29] == mesh.vertices[27]);
  CHECK(total_area(mesh.vertices, mesh.triangles) == doctest::Approx(double(w) * h).epsilon(1e-12));
  for (const Triangle& t : mesh.triangles) CHECK(mien::signed_area(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]) >= 0.0);
  // The lips open: upper inner lip up, lower down; nothing folds.
  auto opened = face;
  opened[27].y -= 4;
  opened[29].y += 4;
  CHECK(mien::find_foldovers(mesh.triangles, mesh.vertices, mien::moved_vertices(mesh, opened)).empty());
}

TEST_CASE("mesh: a face near the image corner keeps its ring inside and covers the image") {
  const int w = 300, h = 300;
  auto face = mien::test::neutral_face(w, h);
  for (Vec2& p : face) p -= Vec2{100, 100};  // the brows 8 pixels from the top-left corner
  const mien::Mesh mesh = mien::build_face_mesh(face, w, h);
  int clipped = 0;
  for (std::size_t k = 30; k + 8 < mesh.vertices.size(); ++k) {  // ring anchors
    const Vec2 p = mesh.vertices[k];
    CHECK(p.x >= 1);
    CHECK(p.y >= 1);
    CHECK(p.x <= w - 1);
    CHECK(p.y <= h - 1);
    clipped += p.x == 1 || p.y == 1;
  }
  CHECK(clipped >= 2);
  CHECK(total_area(mesh.vertices, mesh.triangles) == doctest::Approx(double(w) * h).epsilon(1e-12));
  check_delaunay(mesh.vertices, mesh.triangles);
}

TEST_CASE("mesh: point meshes cover the image") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(0.5, 399.5), y(0.5, 299.5);
  mien::Shape points;
  for (int k = 0; k < 68; ++k) points.push_back({x(rng), y(rng)});
  const mien::Mesh mesh = mien::build_point_mesh(points, 400, 300);
  CHECK(mesh.landmark_count == 68);
  CHECK(mesh.vertices.size() == 76);
  CHECK(mesh.triangles.size() == 2 * 76 - 8 - 2);
  CHECK(total_area(mesh.vertices, mesh.triangles) == doctest::Approx(400.0 * 300.0).epsilon(1e-12));
  // A point on an image corner takes the corner's place.
  points[0] = {0, 0};
  CHECK(mien::build_point_mesh(points, 400, 300).vertices.size() == 75);
  CHECK_THROWS_AS(mien::build_point_mesh({}, 400, 300), mien::DataError);
}

TEST_CASE("mesh: face meshes of every real London neutral face") {
  const auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  std::ifstream in(*data / "london" / "fcp30.csv");
  std::string line;
  std::getline(in, line);  // header
  int faces = 0;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string subject, expression, source, value;
    std::getline(fields, subject, ',');
    std::getline(fields, expression, ',');
    std::getline(fields, source, ',');
    if (expression != "neutral") continue;
    mien::Shape face;
    std::vector<double> numbers;
    while (std::getline(fields, value, ',')) numbers.push_back(std::stod(value));
    REQUIRE(numbers.size() == 60);
    for (int i = 0; i < 30; ++i) face.push_back({numbers[2 * i], numbers[2 * i + 1]});
    CAPTURE(subject);
    const mien::Mesh mesh = mien::build_face_mesh(face, 675, 675);
    CHECK(mesh.triangles.size() == 90);
    CHECK(total_area(mesh.vertices, mesh.triangles) == doctest::Approx(675.0 * 675.0).epsilon(1e-12));
    ++faces;
  }
  CHECK(faces > 60);
}

TEST_CASE("mesh: triangle files") {
  const auto good = write_temp_text("good.txt", "# three triangles\n0 1 2\n\n  2 3 0  # trailing comment\r\n1\t3 2\n");
  CHECK(mien::read_triangles(good, 4) == std::vector<Triangle>{{0, 1, 2}, {2, 3, 0}, {1, 3, 2}});
  CHECK(triangles_error(write_temp_text("a.txt", "0 1 2\n0 1 x\n"), 4).find("line 2: expected three vertex indices") !=
        std::string::npos);
  CHECK(triangles_error(write_temp_text("b.txt", "0 1\n"), 4).find("line 1: expected three") != std::string::npos);
  CHECK(triangles_error(write_temp_text("c.txt", "0 1 2 3\n"), 4).find("line 1: more than three") != std::string::npos);
  CHECK(triangles_error(write_temp_text("d.txt", "\n\n0 1 4\n"), 4).find("line 3: vertex index 4 is out of range (the mesh has 4 vertices)") !=
        std::string::npos);
  CHECK(triangles_error(write_temp_text("e.txt", "0 -1 2\n"), 4).find("line 1: vertex index -1") != std::string::npos);
  CHECK(triangles_error(write_temp_text("f.txt", "0 2 2\n"), 4).find("line 1: a triangle needs three different") !=
        std::string::npos);
  CHECK(triangles_error(write_temp_text("g.txt", "# nothing\n"), 4).find("no triangles") != std::string::npos);
  CHECK(triangles_error(write_temp_text("h.txt", "0 1 2.5\n"), 4).find("line 1: expected three") != std::string::npos);
  const std::string missing = (mien::test::temp_dir("mesh-missing") / "none.txt").string();
  CHECK(triangles_error(missing, 4).find(missing) == 0);
}
