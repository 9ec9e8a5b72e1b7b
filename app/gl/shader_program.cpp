#include "gl/shader_program.h"

#include <algorithm>

#include "gl/gl_error.h"
#include "mien/assert.h"

namespace mien::gl {
namespace {

/// The "#version ..." line of a source, for error messages.
std::string version_line(const std::string& text) {
  auto at = text.find("#version");
  if (at == std::string::npos) return "no #version line";
  auto end = text.find('\n', at);
  return text.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

std::string context_glsl() {
  const GLubyte* s = glGetString(GL_SHADING_LANGUAGE_VERSION);
  return s ? reinterpret_cast<const char*>(s) : "unknown";
}

std::string shader_log(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

std::string program_log(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  glGetProgramInfoLog(program, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

GLuint compile(GLenum stage, const ShaderSource& source) {
  GLuint shader = glCreateShader(stage);
  const char* text = source.text.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string log = shader_log(shader);
    glDeleteShader(shader);
    throw GlFailure(source.origin + ": shader failed to compile (" + version_line(source.text) +
                        ", context GLSL " + context_glsl() + "):\n" + log);
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const ShaderSource& vertex, const ShaderSource& fragment,
                             const std::vector<std::string>& uniforms) {
  GLuint vs = compile(GL_VERTEX_SHADER, vertex);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, fragment);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);  // flagged; freed with the program
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string log = program_log(program_);
    glDeleteProgram(program_);
    throw GlFailure(vertex.origin + " + " + fragment.origin + ": program failed to link (" +
                        version_line(vertex.text) + ", context GLSL " + context_glsl() + "):\n" + log);
  }
  for (const auto& name : uniforms) {
    GLint location = glGetUniformLocation(program_, name.c_str());
    if (location < 0) {
      glDeleteProgram(program_);
      throw GlFailure(vertex.origin + " + " + fragment.origin + ": uniform '" + name +
                          "' is not an active uniform of the linked program");
    }
    uniforms_.emplace_back(name, location);
  }
  check_gl(("building program " + vertex.name + " + " + fragment.name).c_str());
}

ShaderProgram::~ShaderProgram() {
  if (program_) glDeleteProgram(program_);
}

GLint ShaderProgram::uniform(const std::string& name) const {
  for (const auto& [n, location] : uniforms_)
    if (n == name) return location;
  MIEN_ASSERT(false, "uniform " + name + " was not declared when the program was built");
  return -1;
}

std::unique_ptr<ShaderProgram> make_program(const std::string& vertex_name, const std::string& fragment_name,
                           const std::vector<std::string>& uniforms) {
  return std::make_unique<ShaderProgram>(load_shader_source(vertex_name),
                                         load_shader_source(fragment_name), uniforms);
}

}  // namespace mien::gl
