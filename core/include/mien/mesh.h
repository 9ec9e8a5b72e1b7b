#pragma once
// The warp mesh: one triangulation made on the neutral face, reused for the
// expressive face (design.md, "One topology").
//
// Vertices = the landmarks first (in schema order), then fixed anchors: a ring around
// the face (so the deformation stays on the face) and points on the image border (so
// the mesh covers the whole image). Anchors never move. All coordinates in pixels.

#include <array>
#include <vector>

#include "mien/types.h"

namespace mien {

using Triangle = std::array<int, 3>;  ///< vertex indices, counter-clockwise on screen

struct Mesh {
  std::vector<Vec2> vertices;          ///< pixels: landmarks, then anchors
  std::vector<Triangle> triangles;
  std::size_t landmark_count = 0;      ///< vertices[0 .. landmark_count) are landmarks
};

/// Delaunay triangulation of a point set (Bowyer-Watson). Triangles oriented
/// counter-clockwise in screen space (y down). Duplicate points are an error
/// (DataError naming the indices).
std::vector<Triangle> delaunay_triangulation(const std::vector<Vec2>& points);

/// Mesh for a face: landmarks + face ring + image border anchors, triangulated.
/// The ring is an ellipse around the landmarks' bounding box, grown by `ring_margin`
/// (fraction of the face size), clipped to the image.
Mesh build_face_mesh(const Shape& landmarks, int image_width, int image_height,
                     double ring_margin = 0.6);

/// Mesh for an arbitrary point set (mien warp): points + image border anchors.
Mesh build_point_mesh(const Shape& points, int image_width, int image_height);

/// The mesh's vertices with the landmarks replaced by `landmarks` (anchors unchanged).
std::vector<Vec2> moved_vertices(const Mesh& mesh, const Shape& landmarks);

/// Signed area in screen space (positive = counter-clockwise as drawn, y down).
double signed_area(Vec2 a, Vec2 b, Vec2 c);

/// Indices of triangles whose orientation flipped (or collapsed) between the
/// reference vertices and the moved ones: fold-overs, to be shown to the user.
std::vector<int> find_foldovers(const std::vector<Triangle>& triangles,
                                const std::vector<Vec2>& reference,
                                const std::vector<Vec2>& moved);

/// Reads "i j k" lines (comments with #); FileError on a bad line or index.
std::vector<Triangle> read_triangles(const std::string& path, std::size_t vertex_count);

}  // namespace mien
