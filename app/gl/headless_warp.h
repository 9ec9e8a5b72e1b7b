#pragma once
// The GPU warp without a window: an OSMesa context (OpenGL 3.3 core) runs the same
// renderer the app uses, and the result is read back into a core Image.
// No GL type appears in this header.

#include <string>
#include <vector>

#include "mien/image.h"
#include "mien/mesh.h"

namespace mien::gl {

/// Thrown when no usable GL is available (no OSMesa, GL too old), or a shader fails
/// to compile/link (the message names the shader file and carries its log). The CLI
/// catches it, warns, and falls back to the CPU warper.
class GlUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Same contract as mien::warp_image (warp.h): destination starts as a copy of source,
/// each triangle's `from` vertices (source pixels) land on its `to` vertices.
Image warp_image_headless(const Image& source, const std::vector<Vec2>& from,
                          const std::vector<Vec2>& to, const std::vector<Triangle>& triangles);

}  // namespace mien::gl
