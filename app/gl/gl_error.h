#pragma once
// The one exception the GL module throws. No GL type appears in this header.

#include <stdexcept>
#include <string>

namespace mien::gl {

/// Thrown when no usable GL is available (no OSMesa, GL too old), a GL call reports
/// an error (the message names the operation), or a shader fails to compile/link (the
/// message names the shader file, the GLSL version and carries the info log). Callers
/// that can (the CLI) catch it, warn, and fall back to the CPU warper.
class GlUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mien::gl
