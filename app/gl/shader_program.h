#pragma once
// Internal to app/gl: building programs from shader_source.h's sources, with checked
// interfaces (style.md habit 3).

#include <memory>
#include <string>
#include <vector>

#include "gl/gl_check.h"
#include "gl/shader_source.h"

namespace mien::gl {

/// A linked program whose uniforms were all found (a uniform the GLSL compiler
/// optimised away or misspelt fails here, not silently at draw time).
class ShaderProgram {
 public:
  /// Compiles both stages and links them. GlFailure on failure, with the shader's
  /// origin (file), its #version, the context's GLSL version and the info log.
  /// Also GlFailure when one of `uniforms` is not an active uniform.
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
