#include "gl/canvas.h"

#include <cstring>

#include "gl/gl_check.h"
#include "mien/assert.h"

namespace mien::gl {

struct Canvas::Impl {
  GLuint texture = 0, framebuffer = 0;
  int width = 0, height = 0;
  GLint saved_framebuffer = 0;
  GLint saved_viewport[4] = {0, 0, 0, 0};
  bool open = false;
};

Canvas::Canvas() : impl_(std::make_unique<Impl>()) {
  glGenTextures(1, &impl_->texture);
  glGenFramebuffers(1, &impl_->framebuffer);
  check_gl("creating a canvas");
}

Canvas::~Canvas() {
  glDeleteFramebuffers(1, &impl_->framebuffer);
  glDeleteTextures(1, &impl_->texture);
}

void Canvas::resize(int width, int height) {
  MIEN_ASSERT(width > 0 && height > 0, "Canvas::resize: a positive size");
  Impl& m = *impl_;
  if (width == m.width && height == m.height) return;
  glBindTexture(GL_TEXTURE_2D, m.texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  glBindTexture(GL_TEXTURE_2D, 0);
  check_gl("allocating the canvas texture");
  StateScope scope;
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m.framebuffer);
  glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m.texture, 0);
  check_framebuffer("canvas");
  m.width = width;
  m.height = height;
}

void Canvas::begin(glm::vec4 background) {
  Impl& m = *impl_;
  MIEN_ASSERT(m.width > 0, "Canvas::resize first");
  MIEN_ASSERT(!m.open, "Canvas::begin twice without end");
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &m.saved_framebuffer);
  glGetIntegerv(GL_VIEWPORT, m.saved_viewport);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m.framebuffer);
  glViewport(0, 0, m.width, m.height);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(background.x, background.y, background.z, background.w);
  glClear(GL_COLOR_BUFFER_BIT);
  check_gl("starting to draw into a canvas");
  m.open = true;
}

void Canvas::end() {
  Impl& m = *impl_;
  MIEN_ASSERT(m.open, "Canvas::end without begin");
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(m.saved_framebuffer));
  glViewport(m.saved_viewport[0], m.saved_viewport[1], m.saved_viewport[2], m.saved_viewport[3]);
  m.open = false;
  check_gl("finishing a canvas");
}

unsigned Canvas::texture_id() const { return impl_->texture; }
int Canvas::width() const { return impl_->width; }
int Canvas::height() const { return impl_->height; }

Image Canvas::read_back() const {
  const Impl& m = *impl_;
  MIEN_ASSERT(m.width > 0, "Canvas::resize first");
  StateScope scope;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, m.framebuffer);
  Image upside_down(m.width, m.height, 4);
  GLint old_alignment = 4;
  glGetIntegerv(GL_PACK_ALIGNMENT, &old_alignment);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, m.width, m.height, GL_RGBA, GL_UNSIGNED_BYTE, upside_down.pixels.data());
  glPixelStorei(GL_PACK_ALIGNMENT, old_alignment);
  check_gl("reading back a canvas");
  Image image(m.width, m.height, 4);
  for (int y = 0; y < m.height; ++y)
    std::memcpy(image.row(y), upside_down.row(m.height - 1 - y), image.stride());
  return image;
}

}  // namespace mien::gl
