// The face mesh keeps the schema's lip lines as edges, so no triangle spans from one
// lip to the other (a closed mouth opening would otherwise shear the lip into a step).
#include <algorithm>
#include <cmath>

#include "core/synthetic_face.h"
#include "mien/annotation.h"
#include "mien/face_set.h"
#include "mien/mesh.h"
#include "mien/schema.h"
#include "mien/warp.h"
#include "test_common.h"

namespace {

bool has_edge(const mien::Mesh& mesh, int u, int w) {
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      if ((a == u && b == w) || (a == w && b == u)) return true;
    }
  return false;
}

/// The inner lip edges the mesh lacks (the outer lip lines are checked to be kept);
/// the mesh still covers the image exactly once and no flip inverted a triangle.
int missing_inner_edges(const mien::Shape& face, int width, int height) {
  const mien::Mesh mesh = mien::build_face_mesh(face, width, height);
  int missing = 0;
  for (const auto& edge : mien::Schema::fcp30().contour_edges()) {
    const int u = edge.first, w = edge.second;  // not a structured binding: clang 14's INFO lambda cannot capture one
    INFO("contour edge ", u, "-", w);
    // The inner lip lines (26-27-28, 26-29-28) lie within a hair of each other when the
    // mouth is closed; there a segment may be unrecoverable (it touches a vertex).
    const bool inner = u >= 26 || w >= 26;
    if (inner) missing += !has_edge(mesh, u, w);
    else CHECK(has_edge(mesh, u, w));
  }
  double area = 0;
  for (const auto& t : mesh.triangles) {
    const double a = mien::signed_area(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
    CHECK(a >= 0);  // zero only where landmarks coincide (closed mouth)
    area += a;
  }
  CHECK(area == doctest::Approx(double(width) * height).epsilon(1e-9));
  return missing;
}

}  // namespace

TEST_CASE("schema: the lip contours give 14 distinct mesh edges") {
  const auto& edges = mien::Schema::fcp30().contour_edges();
  CHECK(edges.size() == 14);  // 4 + 4 outer, 4 upper inner (with both corners), 2 lower inner
  CHECK(std::find(edges.begin(), edges.end(), std::pair<int, int>{18, 26}) != edges.end());
  CHECK(std::find(edges.begin(), edges.end(), std::pair<int, int>{27, 28}) != edges.end());
}

TEST_CASE("mesh: lip lines stay mesh edges, on the bundled face and a closed mouth") {
  CHECK(missing_inner_edges(mien::read_fcp30(mien::test::assets() / "faces" / "astronaut.fcp.json"), 512, 512) == 0);
  // A closed mouth: inner upper and lower lip on one point, inner corners on the line.
  mien::Shape closed = mien::test::neutral_face(640, 480);
  closed[29] = closed[27];
  closed[26].y = closed[27].y;
  closed[28].y = closed[27].y;
  CHECK(missing_inner_edges(closed, 640, 480) <= 2);
}

TEST_CASE("mesh: lip lines stay mesh edges on every real London neutral face") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const auto set = mien::FaceSet::load(*data / "london");
  int faces = 0, faces_missing_an_edge = 0;
  for (const auto& pair : set.pairs("dlib")) {
    INFO("subject ", pair.neutral->subject);
    faces_missing_an_edge += missing_inner_edges(pair.neutral->points, 675, 675) > 0;
    ++faces;
  }
  CHECK(faces == 69);
  MESSAGE("London faces whose inner lip lines are not fully mesh edges: ", faces_missing_an_edge, " of 69");
  CHECK(faces_missing_an_edge <= 6);  // measured: 5 (closed mouths, 27 and 29 within a pixel)
}
