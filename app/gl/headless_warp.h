#pragma once
// The GPU warp without a window: an OSMesa context (OpenGL 3.3 core) runs the same
// renderer the app uses, and the result is read back into a core Image.
// No GL type appears in this header.

#include <string>
#include <vector>

#include "gl/gl_error.h"
#include "mien/image.h"
#include "mien/mesh.h"
#include "mien/synthesis.h"

namespace mien::gl {

/// Same contract as mien::warp_image (warp.h): destination starts as a copy of source,
/// each triangle's `from` vertices (source pixels) land on its `to` vertices.
/// Creates (once per process, then reuses) an OSMesa core 3.3 context; throws
/// GlUnavailable when it cannot be had, GlFailure when a shader or a GL call fails
/// (gl_error.h: only the first is a reason to fall back to the CPU). Not for processes that
/// already drive another GL context (the loaded function pointers are global): the
/// app uses WarpRenderer::read_back() on its own context instead.
Image warp_image_headless(const Image& source, const std::vector<Vec2>& from,
                          const std::vector<Vec2>& to, const std::vector<Triangle>& triangles);

/// The same with `layer` (e.g. mouth_interior_layer) drawn over the warp, as
/// WarpRenderer::set_layer draws it: the GPU counterpart of warp_image followed by
/// composite_layer (render_face on the GPU). An empty layer draws nothing.
Image warp_image_headless(const Image& source, const std::vector<Vec2>& from,
                          const std::vector<Vec2>& to, const std::vector<Triangle>& triangles,
                          const ImageLayer& layer);

}  // namespace mien::gl
