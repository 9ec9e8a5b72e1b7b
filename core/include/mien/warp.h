#pragma once
// The CPU warper: scanline inverse mapping of each destination triangle with bilinear
// sampling (docs/design-notes.md, "Conventions that decide correctness"):
//  - a destination pixel (i, j) is covered by a triangle when its centre (i+.5, j+.5) is
//    inside, with the top-left fill rule for centres exactly on an edge, so triangles
//    sharing an edge write each pixel exactly once. Vertices are first snapped to 1/256
//    pixel (llvmpipe's 8 sub-pixel bits), then the tests are exact integer arithmetic.
//    In image space, y down: a top edge is horizontal with the triangle below it, a
//    left edge is non-horizontal with the triangle to its right. A GL renderer that
//    draws image row 0 into framebuffer row 0 (no y flip) and reads it back with
//    glReadPixels sees the same rule (see rasterize.inl);
//  - the pixel centre is mapped into the source triangle by the triangle's affine map
//    (the barycentric interpolation of the source vertices);
//  - the source is sampled bilinearly between texel centres, clamped at the border
//    (GL_CLAMP_TO_EDGE), which is exactly what the GPU path does. Positions are
//    rounded to 1/4096 texel and blended with 14-bit integer weights: against a double
//    precision warp the result is within 1 level (PSNR > 70 dB on noisy test images),
//    and a sample at a texel centre returns the texel bit-exactly (so the identity
//    mesh, or an integer translation, reproduces the input exactly);
//  - triangles whose three vertices do not move are copied span by span.
// Pixels covered by no triangle keep what `destination` held (callers start from a
// copy of the source, or a background). Folded triangles (see find_foldovers) are
// drawn like any other, in triangle order; degenerate destination triangles draw
// nothing.

#include <vector>

#include "mien/image.h"
#include "mien/mesh.h"

namespace mien {

struct WarpOptions {
  /// 1 = single-threaded; 0 = hardware concurrency. Threads take horizontal bands of
  /// the destination (at least 16 rows each); the output does not depend on the count.
  int threads = 1;
};

/// Warps `source` so that each triangle's `from` vertices land on its `to` vertices.
/// `from` and `to` are pixels in source and destination (same length, indexed by the
/// triangles); `destination` must already have its size and the source's channel
/// count (1 to 4), and must not be `source` (asserted). Throws nothing.
void warp_triangles(const Image& source, const std::vector<Vec2>& from,
                    const std::vector<Vec2>& to, const std::vector<Triangle>& triangles,
                    Image& destination, const WarpOptions& options = {});

/// Convenience: destination = copy of source, then warp_triangles.
Image warp_image(const Image& source, const std::vector<Vec2>& from,
                 const std::vector<Vec2>& to, const std::vector<Triangle>& triangles,
                 const WarpOptions& options = {});

/// Calls visit(x, y) for every pixel whose centre the triangle covers, under the
/// top-left fill rule, clipped to [0, width) x [0, height), row by row from the top.
/// a, b, c in pixels, either winding. Shared by the warper and by tests of coverage;
/// detail::rasterize_spans gives the same coverage as row spans.
template <class Visit>
void rasterize_triangle(Vec2 a, Vec2 b, Vec2 c, int width, int height, Visit&& visit);

}  // namespace mien

#include "mien/detail/rasterize.inl"
