#pragma once
// The CPU warper: scanline inverse mapping of each destination triangle with bilinear
// sampling (design.md "Conventions that decide correctness"):
//  - a destination pixel (i, j) is covered by a triangle when its centre (i+.5, j+.5) is
//    inside, with the top-left fill rule for centres exactly on an edge, so triangles
//    sharing an edge write each pixel exactly once;
//  - the pixel centre is mapped into the source triangle with barycentric coordinates;
//  - the source is sampled bilinearly between texel centres, clamped at the border
//    (GL_CLAMP_TO_EDGE), which is exactly what the GPU path does.
// Pixels covered by no triangle keep what `destination` held (callers start from a
// copy of the source, or a background).

#include <vector>

#include "mien/image.h"
#include "mien/mesh.h"

namespace mien {

struct WarpOptions {
  int threads = 1;  ///< 1 = single-threaded; 0 = hardware concurrency
};

/// Warps `source` so that each triangle's `from` vertices land on its `to` vertices.
/// `from` and `to` are pixels in source and destination; `destination` must already
/// have its size and the source's channel count (asserted).
void warp_triangles(const Image& source, const std::vector<Vec2>& from,
                    const std::vector<Vec2>& to, const std::vector<Triangle>& triangles,
                    Image& destination, const WarpOptions& options = {});

/// Convenience: destination = copy of source, then warp_triangles.
Image warp_image(const Image& source, const std::vector<Vec2>& from,
                 const std::vector<Vec2>& to, const std::vector<Triangle>& triangles,
                 const WarpOptions& options = {});

/// Calls visit(x, y) for every pixel whose centre the triangle covers, under the
/// top-left fill rule. Shared by the warper and by tests of coverage.
template <class Visit>
void rasterize_triangle(Vec2 a, Vec2 b, Vec2 c, int width, int height, Visit&& visit);

}  // namespace mien

#include "mien/detail/rasterize.inl"
