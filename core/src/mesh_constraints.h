#pragma once
// Edge recovery: makes given segments edges of an existing triangulation by flipping
// the edges that cross them (Sloan's method, brute force for our ~100 triangles).
// Internal to mesh.cpp.

#include <utility>
#include <vector>

#include "mien/mesh.h"

namespace mien::detail {

/// Flips edges of `triangles` (over `points`) until each segment of `edges` is an edge,
/// keeping every triangle's orientation. A segment that cannot be recovered (it would
/// pass through another vertex) is left as the triangulation has it. The triangle count
/// and the covered area never change.
void recover_edges(const std::vector<Vec2>& points, std::vector<Triangle>& triangles,
                   const std::vector<std::pair<int, int>>& edges);

/// True when some triangle of `tris` has the edge u-w (either direction).
bool has_edge(const std::vector<Triangle>& tris, int u, int w);

}  // namespace mien::detail
