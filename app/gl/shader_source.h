#pragma once
// Where GLSL sources come from (no GL here, so tests and tools can use it freely).
// A shader is read from, in order:
//   $MIEN_SHADERS/<name>, then the source tree's shaders/<name> (compiled in as
//   MIEN_DEFAULT_SHADER_DIR), then the copy embedded at build time
// so a compile error names the real file and can be fixed without rebuilding.

#include <string>

namespace mien::gl {

struct ShaderSource {
  std::string name;    ///< e.g. "warp.frag"
  std::string origin;  ///< the file it was read from, or "embedded copy of <name>"
  std::string text;
};

/// Throws GlFailure when no file and no embedded copy of `name` exists.
ShaderSource load_shader_source(const std::string& name);

/// The copy of `name` embedded at build time, or nullptr.
const char* embedded_shader_text(const std::string& name);

}  // namespace mien::gl
