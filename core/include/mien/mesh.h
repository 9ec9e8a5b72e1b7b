#pragma once
// The warp mesh: one triangulation made on the neutral face, reused for the
// expressive face (docs/design-notes.md, "Conventions that decide correctness": one topology).
//
// Vertices = the landmarks first (in schema order), then fixed anchors: a ring around
// the face (so the deformation stays on the face) and points on the image border (so
// the mesh covers the whole image). Anchors never move. All coordinates in pixels.

#include <array>
#include <string>
#include <vector>

#include "mien/types.h"

namespace mien {

using Triangle = std::array<int, 3>;  ///< vertex indices, counter-clockwise on screen

struct Mesh {
  std::vector<Vec2> vertices;          ///< pixels: landmarks, then anchors
  std::vector<Triangle> triangles;
  std::size_t landmark_count = 0;      ///< vertices[0 .. landmark_count) are landmarks
  /// vertices[landmark_count .. landmark_count + derived_count) are derived points
  /// (derived_points.h: moved by a rule of the landmarks' motion), then the anchors.
  std::size_t derived_count = 0;
};

/// Anchors on the face ring of build_face_mesh.
inline constexpr int kFaceRingAnchors = 12;

/// Delaunay triangulation of a point set (Bowyer-Watson with ghost triangles, so
/// collinear hull points such as border anchors are fine). Every point becomes a vertex;
/// triangles are oriented counter-clockwise in screen space (signed_area > 0). For n
/// points with h on the convex hull's boundary there are 2n - h - 2 triangles.
/// DataError for fewer than 3 points, all points collinear, a non-finite coordinate, or
/// duplicate points (naming the indices).
std::vector<Triangle> delaunay_triangulation(const std::vector<Vec2>& points);

/// Mesh for a face: landmarks (pixels), then kFaceRingAnchors ring anchors, then 8
/// border anchors (the image corners (0,0), (W,0), (W,H), (0,H) and the middle of each
/// side), so the triangles cover exactly [0,W] x [0,H]. The ring is an ellipse through
/// the corners of the landmarks' bounding box, grown by `ring_margin` times the face
/// size (larger bounding-box side) / 2, clipped one pixel inside the image; anchors
/// within a pixel of another vertex are dropped. With every anchor kept and the
/// landmarks inside the image, FCP30 gives 2*50 - 8 - 2 = 90 triangles. Landmarks that
/// coincide (a closed mouth) are separated by a hair for the triangulation only.
/// DataError for no landmarks or a non-finite coordinate.
Mesh build_face_mesh(const Shape& landmarks, int image_width, int image_height,
                     double ring_margin = 0.6);

/// build_face_mesh with `derived` points (pixels; derived_points.h) as vertices right
/// after the landmarks (Mesh::derived_count): the ring is drawn round the landmarks and
/// the derived points together, and an FCP30 face keeps its lip lines as edges. With no
/// derived points it is build_face_mesh.
Mesh build_face_mesh(const Shape& landmarks, const std::vector<Vec2>& derived, int image_width, int image_height,
                     double ring_margin = 0.6);

/// The neutral landmarks a face rig is built on. For an FCP30 face whose inner lips
/// touch (lip.inner.lower less than kTouchingLips base below lip.inner.upper along the
/// face's vertical, or above it), both are placed on their midpoint: the
/// lips of a closed mouth cannot lie across each other, and a detector's pixel of
/// crossing (9 of the 69 London faces) would otherwise make the mouth's own triangles
/// turn over as soon as the lips part. The two triangles between them are then flat in
/// the reference (never reported as folds) and open up as the lips part. Any other shape
/// comes back as given.
inline constexpr double kTouchingLips = 0.02;
Shape mesh_landmarks(const Shape& landmarks);

/// Mesh for an arbitrary point set (mien warp): points (pixels) + the 8 border anchors,
/// triangulated as build_face_mesh does.
Mesh build_point_mesh(const Shape& points, int image_width, int image_height);

/// The mesh's vertices with the landmarks replaced by `landmarks` (derived points and
/// anchors unchanged).
std::vector<Vec2> moved_vertices(const Mesh& mesh, const Shape& landmarks);
/// The same with the derived points replaced by `derived` (one per derived point).
std::vector<Vec2> moved_vertices(const Mesh& mesh, const Shape& landmarks, const std::vector<Vec2>& derived);

/// Signed area in screen space (positive = counter-clockwise as drawn, y down).
double signed_area(Vec2 a, Vec2 b, Vec2 c);

/// Indices of triangles whose orientation flipped (or collapsed to zero area) between
/// the reference vertices and the moved ones: fold-overs, to be shown to the user.
/// Triangles already flat in the reference (coincident landmarks) are never reported.
std::vector<int> find_foldovers(const std::vector<Triangle>& triangles,
                                const std::vector<Vec2>& reference,
                                const std::vector<Vec2>& moved);

/// Reads "i j k" lines (0-based vertex indices; '#' starts a comment; blank lines
/// ignored). FileError naming the line for a malformed line, an index outside
/// [0, vertex_count), a repeated index, or a file with no triangle.
std::vector<Triangle> read_triangles(const std::string& path, std::size_t vertex_count);
/// read_triangles' parser on text in memory; `name` is the file named in messages.
std::vector<Triangle> parse_triangles(const std::string& text, const std::string& name, std::size_t vertex_count);

}  // namespace mien
