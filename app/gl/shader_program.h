#pragma once
// Internal to app/gl: reading GLSL sources and building programs with checked
// interfaces (style.md habit 3). A shader is read from, in order:
//   $MIEN_SHADERS/<name>, then the source tree's shaders/<name> (compiled in as
//   MIEN_DEFAULT_SHADER_DIR), then the copy embedded at build time
// so a compile error names the real file and can be fixed without rebuilding.

#include <memory>
#include <string>
#include <vector>

#include "gl/gl_check.h"

namespace mien::gl {

struct ShaderSource {
  std::string name;    ///< e.g. "warp.frag"
  std::string origin;  ///< the file it was read from, or "embedded copy of <name>"
  std::string text;
};

/// Throws GlUnavailable when no file and no embedded copy of `name` exists.
ShaderSource load_shader_source(const std::string& name);

/// A linked program whose uniforms were all found (a uniform the GLSL compiler
/// optimised away or misspelt fails here, not silently at draw time).
class ShaderProgram {
 public:
  /// Compiles both stages and links them. GlUnavailable on failure, with the shader's
  /// origin (file), its #version, the context's GLSL version and the info log.
  /// Also GlUnavailable when one of `uniforms` is not an active uniform.
  ShaderProgram(const ShaderSource& vertex, const ShaderSource& fragment,
                const std::vector<std::string>& uniforms);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  GLuint id() const { return program_; }
  /// Location of a uniform named in the constructor (asserted).
  GLint uniform(const std::string& name) const;

 private:
  GLuint program_ = 0;
  std::vector<std::pair<std::string, GLint>> uniforms_;
};

/// Convenience: load_shader_source for both names, then build.
std::unique_ptr<ShaderProgram> make_program(const std::string& vertex_name, const std::string& fragment_name,
                           const std::vector<std::string>& uniforms);

}  // namespace mien::gl
