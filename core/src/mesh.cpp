// Face and point meshes: landmarks plus fixed anchors, triangulated once.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "mien/error.h"
#include "mien/mesh.h"
#include "mien/schema.h"
#include "mien/assert.h"
#include "mesh_constraints.h"

namespace mien {
namespace {

/// Anchors closer than this (pixels) to a vertex already in the mesh are dropped.
constexpr double kAnchorMinDistance = 1.0;

/// The image corners and one point in the middle of each side, in pixel space: the
/// corners are the outer corners of the corner pixels, so the mesh covers [0,W]x[0,H].
std::vector<Vec2> border_anchors(int width, int height) {
  const double w = width, h = height;
  return {{0.0, 0.0}, {w / 2, 0.0}, {w, 0.0}, {w, h / 2}, {w, h}, {w / 2, h}, {0.0, h}, {0.0, h / 2}};
}

bool near_any(const std::vector<Vec2>& vertices, Vec2 p, double distance) {
  for (const Vec2& v : vertices)
    if (std::hypot(v.x - p.x, v.y - p.y) < distance) return true;
  return false;
}

/// Triangulates the mesh's vertices. Landmarks that coincide (a closed mouth puts the
/// upper and lower inner lip on one pixel) are separated for the triangulation only,
/// the later one nudged down by a hair, so both keep their own vertex and the triangles
/// between them open up when the expressive face moves them apart.
std::vector<Triangle> triangulate_mesh(const Mesh& mesh, const std::vector<std::pair<int, int>>& keep_edges = {}) {
  std::vector<Vec2> points = mesh.vertices;
  double extent = 1.0;
  for (const Vec2& p : points) extent = std::max({extent, std::abs(p.x), std::abs(p.y)});
  const double nudge = 1e-4 * extent;
  for (std::size_t i = 0; i < mesh.landmark_count; ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (std::hypot(points[i].x - points[j].x, points[i].y - points[j].y) < nudge) points[i].y += nudge;
  std::vector<Triangle> triangles = delaunay_triangulation(points);
  detail::recover_edges(points, triangles, keep_edges);
  return triangles;
}

void check_landmarks(const Shape& landmarks, const char* what) {
  if (landmarks.empty()) throw DataError(std::string(what) + ": no landmarks");
  for (std::size_t i = 0; i < landmarks.size(); ++i)
    if (!std::isfinite(landmarks[i].x) || !std::isfinite(landmarks[i].y))
      throw DataError(std::string(what) + ": landmark " + std::to_string(i) + " has a non-finite coordinate");
}

}  // namespace

Mesh build_face_mesh(const Shape& landmarks, int image_width, int image_height, double ring_margin) {
  return build_face_mesh(landmarks, {}, image_width, image_height, ring_margin);
}

Mesh build_face_mesh(const Shape& landmarks, const std::vector<Vec2>& derived, int image_width, int image_height,
                     double ring_margin) {
  MIEN_ASSERT(image_width > 0 && image_height > 0 && ring_margin >= 0.0, "face mesh: image size and ring margin");
  check_landmarks(landmarks, "face mesh");
  check_landmarks(derived.empty() ? landmarks : derived, "face mesh (derived points)");
  Mesh mesh;
  mesh.vertices = landmarks;
  mesh.vertices.insert(mesh.vertices.end(), derived.begin(), derived.end());
  mesh.landmark_count = landmarks.size();
  mesh.derived_count = derived.size();

  // The ring: an ellipse through the corners of the bounding box of the landmarks and
  // derived points (semi-axes sqrt(2) times the half sides), grown by ring_margin times
  // the face size.
  Vec2 lo = landmarks.front(), hi = landmarks.front();
  for (const Vec2& p : mesh.vertices) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const Vec2 centre = (lo + hi) * 0.5;
  const double face_size = std::max({hi.x - lo.x, hi.y - lo.y, 1.0});
  const double grow = ring_margin * face_size * 0.5;
  const double ax = (hi.x - lo.x) * 0.5 * std::numbers::sqrt2 + grow;
  const double ay = (hi.y - lo.y) * 0.5 * std::numbers::sqrt2 + grow;
  const std::vector<Vec2> border = border_anchors(image_width, image_height);
  // Clipped ring points stay one pixel inside the border so they never sit on it.
  const double inset = std::min({1.0, image_width / 4.0, image_height / 4.0});
  for (int k = 0; k < kFaceRingAnchors; ++k) {
    const double angle = 2.0 * std::numbers::pi * (k + 0.5) / kFaceRingAnchors;
    Vec2 p{centre.x + ax * std::cos(angle), centre.y + ay * std::sin(angle)};
    p.x = std::clamp(p.x, inset, image_width - inset);
    p.y = std::clamp(p.y, inset, image_height - inset);
    if (near_any(mesh.vertices, p, kAnchorMinDistance) || near_any(border, p, kAnchorMinDistance)) continue;
    mesh.vertices.push_back(p);
  }
  for (const Vec2& p : border)
    if (!near_any(mesh.vertices, p, kAnchorMinDistance)) mesh.vertices.push_back(p);
  // An FCP30 face keeps its lip lines as mesh edges (the schema's "contours").
  const Schema& schema = Schema::fcp30();
  mesh.triangles = triangulate_mesh(mesh, landmarks.size() == schema.size() ? schema.contour_edges()
                                                                           : std::vector<std::pair<int, int>>{});
  return mesh;
}

Mesh build_point_mesh(const Shape& points, int image_width, int image_height) {
  MIEN_ASSERT(image_width > 0 && image_height > 0, "point mesh: image size");
  check_landmarks(points, "point mesh");
  Mesh mesh;
  mesh.vertices = points;
  mesh.landmark_count = points.size();
  for (const Vec2& p : border_anchors(image_width, image_height))
    if (!near_any(mesh.vertices, p, kAnchorMinDistance)) mesh.vertices.push_back(p);
  mesh.triangles = triangulate_mesh(mesh);
  return mesh;
}

Shape mesh_landmarks(const Shape& landmarks) {
  const Schema& schema = Schema::fcp30();
  if (landmarks.size() != schema.size()) return landmarks;
  const Vec2 left = landmarks[static_cast<std::size_t>(schema.frame_left())];
  const Vec2 right = landmarks[static_cast<std::size_t>(schema.frame_right())];
  const double base = std::hypot(right.x - left.x, right.y - left.y);
  if (!(base > 0.0)) return landmarks;
  const Vec2 down{-(right.y - left.y) / base, (right.x - left.x) / base};  // the face's down, pixels
  const auto upper = static_cast<std::size_t>(schema.index_of("lip.inner.upper"));
  const auto lower = static_cast<std::size_t>(schema.index_of("lip.inner.lower"));
  Shape out = landmarks;
  // Which of the two the detector misplaced is unknown: both go to their midpoint.
  if (glm::dot(landmarks[lower] - landmarks[upper], down) < kTouchingLips * base)
    out[lower] = out[upper] = 0.5 * (landmarks[upper] + landmarks[lower]);
  return out;
}

std::vector<Vec2> moved_vertices(const Mesh& mesh, const Shape& landmarks) {
  MIEN_ASSERT_EQ(landmarks.size(), mesh.landmark_count, "moved_vertices: one point per landmark of the mesh");
  std::vector<Vec2> out = mesh.vertices;
  std::copy(landmarks.begin(), landmarks.end(), out.begin());
  return out;
}

std::vector<Vec2> moved_vertices(const Mesh& mesh, const Shape& landmarks, const std::vector<Vec2>& derived) {
  MIEN_ASSERT_EQ(derived.size(), mesh.derived_count, "moved_vertices: one point per derived point of the mesh");
  std::vector<Vec2> out = moved_vertices(mesh, landmarks);
  std::copy(derived.begin(), derived.end(), out.begin() + static_cast<std::ptrdiff_t>(mesh.landmark_count));
  return out;
}

double signed_area(Vec2 a, Vec2 b, Vec2 c) {
  return 0.5 * ((b.y - a.y) * (c.x - a.x) - (b.x - a.x) * (c.y - a.y));
}

std::vector<int> find_foldovers(const std::vector<Triangle>& triangles, const std::vector<Vec2>& reference,
                                const std::vector<Vec2>& moved) {
  MIEN_ASSERT_EQ(moved.size(), reference.size(), "find_foldovers: one moved vertex per reference vertex");
  std::vector<int> out;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const Triangle& tri = triangles[t];
    const double before = signed_area(reference[tri[0]], reference[tri[1]], reference[tri[2]]);
    const double after = signed_area(moved[tri[0]], moved[tri[1]], moved[tri[2]]);
    // A triangle already flat in the reference (coincident landmarks) has no
    // orientation to lose; every other one must keep its sign strictly.
    if (before == 0.0) continue;
    if ((before > 0.0 && after <= 0.0) || (before < 0.0 && after >= 0.0)) out.push_back(static_cast<int>(t));
  }
  return out;
}

}  // namespace mien
