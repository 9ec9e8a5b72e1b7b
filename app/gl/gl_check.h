#pragma once
// Internal to app/gl: the glad header and the checks every GL stage ends with.
// Not included by public headers (they stay free of GL types).

#include <glad/gl.h>

#include <string>

namespace mien::gl {

/// Throws GlFailure("GL error GL_INVALID_ENUM after <operation>") when the context
/// has recorded an error; drains every pending error first so the next check is clean.
void check_gl(const char* operation);

/// Throws GlFailure naming `what` and the status when the bound draw framebuffer
/// is not complete.
void check_framebuffer(const char* what);

/// "GL_INVALID_ENUM" etc., or the number in hex.
std::string gl_error_name(GLenum error);

/// Saves the framebuffer bindings, the viewport and the capabilities our drawing
/// switches (scissor, blend, depth, cull) and restores them when destroyed, so
/// rendering into our own targets leaves the caller's (e.g. ImGui's) state as it was.
class StateScope {
 public:
  StateScope();
  ~StateScope();
  StateScope(const StateScope&) = delete;
  StateScope& operator=(const StateScope&) = delete;

 private:
  GLint draw_framebuffer_ = 0;
  GLint read_framebuffer_ = 0;
  GLint viewport_[4] = {0, 0, 0, 0};
  GLboolean scissor_ = GL_FALSE, blend_ = GL_FALSE, depth_ = GL_FALSE, cull_ = GL_FALSE;
};

/// Switches off scissor, blend, depth test and face culling: the state our draws assume.
void plain_draw_state();

}  // namespace mien::gl
