#include "gl/gl_check.h"

#include <cstdio>

#include "gl/gl_error.h"

namespace mien::gl {

std::string gl_error_name(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: break;
  }
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "0x%04x", error);
  return buffer;
}

void check_gl(const char* operation) {
  GLenum first = glGetError();
  if (first == GL_NO_ERROR) return;
  // A context keeps one flag per error kind; drain them so later checks start clean.
  for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
  }
  throw GlFailure("GL error " + gl_error_name(first) + " after " + operation);
}

void check_framebuffer(const char* what) {
  GLenum status = glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
  if (status == GL_FRAMEBUFFER_COMPLETE) return;
  const char* name = status == GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT ? "incomplete attachment"
                     : status == GL_FRAMEBUFFER_UNSUPPORTED         ? "unsupported format"
                     : status == GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT
                         ? "missing attachment"
                         : "incomplete";
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", status);
  throw GlFailure(std::string(what) + ": framebuffer " + name + " (status " + code + ")");
}

namespace {
void set_capability(GLenum cap, GLboolean on) {
  if (on) glEnable(cap); else glDisable(cap);
}
}  // namespace

StateScope::StateScope() {
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_framebuffer_);
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_framebuffer_);
  glGetIntegerv(GL_VIEWPORT, viewport_);
  scissor_ = glIsEnabled(GL_SCISSOR_TEST);
  blend_ = glIsEnabled(GL_BLEND);
  depth_ = glIsEnabled(GL_DEPTH_TEST);
  cull_ = glIsEnabled(GL_CULL_FACE);
}

StateScope::~StateScope() {
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_framebuffer_));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_framebuffer_));
  glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
  set_capability(GL_SCISSOR_TEST, scissor_);
  set_capability(GL_BLEND, blend_);
  set_capability(GL_DEPTH_TEST, depth_);
  set_capability(GL_CULL_FACE, cull_);
}

void plain_draw_state() {
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
}

}  // namespace mien::gl
