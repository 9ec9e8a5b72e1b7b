#include "gl/warp_renderer.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>

#include "gl/gl_check.h"
#include "gl/shader_program.h"
#include "mien/assert.h"

namespace mien::gl {
namespace {

/// Texture formats per channel count. Grey (and grey + alpha) images live in R8 (RG8)
/// textures whose green/blue read red, so they show as grey and the warp shader needs
/// no special case.
struct PixelFormat {
  GLint internal;
  GLenum format;
};

PixelFormat source_format(int channels) {
  switch (channels) {
    case 1: return {GL_R8, GL_RED};
    case 2: return {GL_RG8, GL_RG};
    case 3: return {GL_RGBA8, GL_RGB};  // stored as RGBA (alpha 1): llvmpipe samples 4-byte texels faster
    case 4: return {GL_RGBA8, GL_RGBA};
    default: break;
  }
  MIEN_ASSERT(false, "Image channels must be 1 to 4, got " + std::to_string(channels));
  return {GL_RGBA8, GL_RGBA};
}

GLenum read_format(int channels) {
  return channels == 1 ? GL_RED : channels == 2 ? GL_RG : channels == 3 ? GL_RGB : GL_RGBA;
}

/// The render target has the source's layout (RGB sources are drawn into RGBA, alpha 1).
PixelFormat target_format(int channels) {
  return channels <= 2 ? source_format(channels) : PixelFormat{GL_RGBA8, GL_RGBA};
}

/// A staging texture (made on first use) given storage for `image`'s size, no pixels:
/// begin_source's source and continue_source's target, allocated in frames of their own.
void allocate_staging(GLuint& texture, PixelFormat format, const Image& image, const char* what) {
  if (texture == 0) glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, format.internal, image.width, image.height, 0, format.format, GL_UNSIGNED_BYTE, nullptr);
  glBindTexture(GL_TEXTURE_2D, 0);
  check_gl(what);
}

/// Texture parameters outlive glTexImage2D, so the swizzle is set for every upload.
/// Only the target is swizzled (grey shows as grey wherever it is displayed, e.g. by
/// ImGui); the source stays raw because the warp copies its channels into the target.
void set_swizzle(GLuint texture, int channels) {
  glBindTexture(GL_TEXTURE_2D, texture);
  const GLint grey[4] = {GL_RED, GL_RED, GL_RED, GL_ONE};
  const GLint grey_alpha[4] = {GL_RED, GL_RED, GL_RED, GL_GREEN};
  const GLint colour[4] = {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA};
  glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA,
                   channels == 1 ? grey : channels == 2 ? grey_alpha : colour);
}

void sampler_state(GLuint texture, GLint filter) {
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
}

GLuint make_sampler(GLint filter) {
  GLuint s = 0;
  glGenSamplers(1, &s);
  glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, filter);
  glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, filter);
  glSamplerParameteri(s, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glSamplerParameteri(s, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return s;
}

std::vector<float> to_floats(const std::vector<Vec2>& points) {
  std::vector<float> out;
  out.reserve(points.size() * 2);
  for (const Vec2& p : points) {
    out.push_back(static_cast<float>(p.x));
    out.push_back(static_cast<float>(p.y));
  }
  return out;
}

GLsizeiptr bytes(std::size_t count, std::size_t size) {
  return static_cast<GLsizeiptr>(count * size);
}

}  // namespace

struct WarpRenderer::Impl {
  std::unique_ptr<ShaderProgram> warp;
  std::unique_ptr<ShaderProgram> show;
  std::unique_ptr<ShaderProgram> layer;  // the mouth interior over the warp
  GLuint source_texture = 0, target_texture = 0, layer_texture = 0;
  // begin_source .. continue_source: the next source and target, allocated in steps
  // (llvmpipe takes ~50 ms to allocate a 2000x2000 texture, and two would be 100).
  GLuint pending_texture = 0, pending_target = 0;
  int pending_width = 0, pending_height = 0, pending_channels = 0, pending_rows = 0;
  bool pending = false, pending_target_ready = false;

  /// The source texture now holds a w x h x c image: sizes the target (unless
  /// `target_ready`: it has that size already) and attaches both.
  void adopt_source(int w, int h, int c, bool target_ready);
  GLuint source_framebuffer = 0, target_framebuffer = 0;  // source: read side of the copy
  GLuint mesh_vao = 0, destination_buffer = 0, source_buffer = 0, index_buffer = 0;
  GLuint quad_vao = 0, quad_buffer = 0;
  GLuint nearest_sampler = 0, linear_sampler = 0;
  int width = 0, height = 0, channels = 0;
  std::vector<Vec2> from;               // source vertices, to find the moved triangles
  std::vector<Triangle> triangles;
  std::size_t index_count = 0;          // of the moved triangles, drawn by render()
  bool have_destination = false;
  int layer_x = 0, layer_y = 0, layer_width = 0, layer_height = 0;  // 0 x 0: no layer

  void draw_layer() const;

  /// grey_channels 1 or 2: the texture is raw grey (+ alpha) and is shown as such.
  void draw_texture(GLuint texture, int grey_channels, const ViewTransform& view,
                    bool smooth) const;
};

WarpRenderer::WarpRenderer() : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.warp = make_program("warp.vert", "warp.frag", {"u_image_to_ndc", "u_source", "u_source_size"});
  m.show = make_program("image.vert", "image.frag",
                        {"u_image_to_ndc", "u_image_size", "u_grey_channels", "u_image"});
  m.layer = make_program("layer.vert", "layer.frag", {"u_image_to_ndc", "u_rect", "u_layer", "u_origin", "u_grey"});

  glGenTextures(1, &m.source_texture);
  glGenTextures(1, &m.target_texture);
  glGenTextures(1, &m.layer_texture);
  glGenFramebuffers(1, &m.source_framebuffer);
  glGenFramebuffers(1, &m.target_framebuffer);

  glGenVertexArrays(1, &m.mesh_vao);
  glGenBuffers(1, &m.destination_buffer);
  glGenBuffers(1, &m.source_buffer);
  glGenBuffers(1, &m.index_buffer);
  glBindVertexArray(m.mesh_vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.destination_buffer);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, m.source_buffer);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(1);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.index_buffer);  // recorded in the VAO

  const float corners[8] = {0, 0, 1, 0, 0, 1, 1, 1};
  glGenVertexArrays(1, &m.quad_vao);
  glGenBuffers(1, &m.quad_buffer);
  glBindVertexArray(m.quad_vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.quad_buffer);
  glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(0);
  glBindVertexArray(0);

  m.nearest_sampler = make_sampler(GL_NEAREST);
  m.linear_sampler = make_sampler(GL_LINEAR);
  check_gl("creating the warp renderer's buffers and textures");
}

WarpRenderer::~WarpRenderer() {
  Impl& m = *impl_;
  glDeleteSamplers(1, &m.nearest_sampler);
  glDeleteSamplers(1, &m.linear_sampler);
  glDeleteVertexArrays(1, &m.quad_vao);
  glDeleteBuffers(1, &m.quad_buffer);
  glDeleteVertexArrays(1, &m.mesh_vao);
  GLuint buffers[3] = {m.destination_buffer, m.source_buffer, m.index_buffer};
  glDeleteBuffers(3, buffers);
  GLuint framebuffers[2] = {m.source_framebuffer, m.target_framebuffer};
  glDeleteFramebuffers(2, framebuffers);
  GLuint textures[3] = {m.source_texture, m.target_texture, m.layer_texture};
  glDeleteTextures(3, textures);
  GLuint staging[2] = {m.pending_texture, m.pending_target};
  glDeleteTextures(2, staging);  // zero names are ignored
}

namespace {

void check_source(const Image& source) {
  MIEN_ASSERT(source.width > 0 && source.height > 0, "set_source: a non-empty image");
  MIEN_ASSERT(source.channels >= 1 && source.channels <= 4, "set_source: 1 to 4 channels");
  MIEN_ASSERT_EQ(source.pixels.size(), source.stride() * static_cast<std::size_t>(source.height),
                 "set_source: pixel buffer size");
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  if (source.width > max_size || source.height > max_size)
    throw GlUnavailable("image " + std::to_string(source.width) + "x" + std::to_string(source.height) +
                        " exceeds this context's GL_MAX_TEXTURE_SIZE " + std::to_string(max_size));
}

/// Rows of `source` [y0, y1) into the bound texture (tightly packed: a 3-channel row of
/// odd width is not 4-byte aligned). Image row 0 goes to texture row 0, so texcoord
/// t = source y / height.
void upload_rows(const Image& source, int y0, int y1) {
  GLint old_alignment = 4;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &old_alignment);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const PixelFormat in = source_format(source.channels);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, y0, source.width, y1 - y0, in.format, GL_UNSIGNED_BYTE, source.row(y0));
  glPixelStorei(GL_UNPACK_ALIGNMENT, old_alignment);
}

}  // namespace

void WarpRenderer::set_source(const Image& source) {
  check_source(source);
  Impl& m = *impl_;
  m.pending = false;  // a whole upload replaces a staged one

  // Rows are tightly packed: a 3-channel row of odd width is not 4-byte aligned.
  GLint old_alignment = 4;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &old_alignment);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  PixelFormat in = source_format(source.channels);
  glBindTexture(GL_TEXTURE_2D, m.source_texture);
  // Image row 0 goes to texture row 0, so texcoord t = source y / height.
  glTexImage2D(GL_TEXTURE_2D, 0, in.internal, source.width, source.height, 0, in.format,
               GL_UNSIGNED_BYTE, source.pixels.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, old_alignment);
  m.adopt_source(source.width, source.height, source.channels, false);
}

void WarpRenderer::begin_source(const Image& source) {
  check_source(source);
  Impl& m = *impl_;
  allocate_staging(m.pending_texture, source_format(source.channels), source, "allocating the next source texture");
  m.pending_width = source.width;
  m.pending_height = source.height;
  m.pending_channels = source.channels;
  m.pending_rows = 0;
  m.pending = true;
  m.pending_target_ready = false;
}

bool WarpRenderer::continue_source(const Image& source, double budget_ms) {
  Impl& m = *impl_;
  MIEN_ASSERT(m.pending, "continue_source: begin_source first");
  MIEN_ASSERT(source.width == m.pending_width && source.height == m.pending_height && source.channels == m.pending_channels,
              "continue_source: the image begin_source was given");
  if (m.pending_rows < source.height) {
    // Bands of about 256 KB (0.1 ms each here: uploading is cheap, allocating is not).
    const int band = std::max(1, static_cast<int>((256u * 1024u) / source.stride()));
    const auto start = std::chrono::steady_clock::now();
    glBindTexture(GL_TEXTURE_2D, m.pending_texture);
    do {
      const int y1 = std::min(source.height, m.pending_rows + band);
      upload_rows(source, m.pending_rows, y1);
      m.pending_rows = y1;
    } while (m.pending_rows < source.height &&
             std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() < budget_ms);
    glBindTexture(GL_TEXTURE_2D, 0);
    check_gl("uploading the next source texture");
    return false;
  }
  if (!m.pending_target_ready) {  // a call of its own: the allocation is most of a budget
    allocate_staging(m.pending_target, target_format(source.channels), source, "allocating the next warp target texture");
    m.pending_target_ready = true;
    return false;
  }
  // The old source and target become the next staging textures.
  std::swap(m.source_texture, m.pending_texture);
  std::swap(m.target_texture, m.pending_target);
  m.pending = false;
  m.pending_target_ready = false;
  m.adopt_source(source.width, source.height, source.channels, true);
  return true;
}

bool WarpRenderer::source_pending() const { return impl_->pending; }

void WarpRenderer::Impl::adopt_source(int w, int h, int c, bool target_ready) {
  Impl& m = *this;
  sampler_state(m.source_texture, GL_LINEAR);
  set_swizzle(m.source_texture, 4);  // raw: the warp writes the channels as they are
  check_gl("uploading the source image as a texture");

  PixelFormat out = target_format(c);
  glBindTexture(GL_TEXTURE_2D, m.target_texture);
  if (!target_ready) glTexImage2D(GL_TEXTURE_2D, 0, out.internal, w, h, 0, out.format, GL_UNSIGNED_BYTE, nullptr);
  sampler_state(m.target_texture, GL_LINEAR);
  set_swizzle(m.target_texture, c);
  glBindTexture(GL_TEXTURE_2D, 0);
  check_gl("allocating the warp target texture");

  StateScope scope;
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m.target_framebuffer);
  glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m.target_texture, 0);
  check_framebuffer("warp target");
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m.source_framebuffer);
  glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m.source_texture, 0);
  check_framebuffer("source image as a copy source");
  check_gl("attaching the warp framebuffers");

  m.width = w;
  m.height = h;
  m.channels = c;
  m.layer_width = m.layer_height = 0;  // a layer belongs to one image
}

void WarpRenderer::set_layer(const ImageLayer& layer) {
  Impl& m = *impl_;
  if (layer.empty()) {
    m.layer_width = m.layer_height = 0;
    return;
  }
  MIEN_ASSERT_EQ(layer.rgba.channels, 4, "set_layer: a layer is RGBA");
  MIEN_ASSERT_EQ(layer.rgba.pixels.size(), layer.rgba.stride() * static_cast<std::size_t>(layer.rgba.height),
                 "set_layer: pixel buffer size");
  GLint old_alignment = 4;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &old_alignment);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);  // RGBA rows are whole words
  glBindTexture(GL_TEXTURE_2D, m.layer_texture);
  if (layer.rgba.width == m.layer_width && layer.rgba.height == m.layer_height)
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, layer.rgba.width, layer.rgba.height, GL_RGBA, GL_UNSIGNED_BYTE,
                    layer.rgba.pixels.data());
  else
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, layer.rgba.width, layer.rgba.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 layer.rgba.pixels.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, old_alignment);
  sampler_state(m.layer_texture, GL_NEAREST);  // texelFetch ignores it; set for completeness
  glBindTexture(GL_TEXTURE_2D, 0);
  check_gl("uploading the mouth-interior layer");
  m.layer_x = layer.x;
  m.layer_y = layer.y;
  m.layer_width = layer.rgba.width;
  m.layer_height = layer.rgba.height;
}

void WarpRenderer::set_mesh(const std::vector<Vec2>& from, const std::vector<Triangle>& triangles) {
  Impl& m = *impl_;
  for ([[maybe_unused]] const Triangle& t : triangles)
    for (int v : t) MIEN_ASSERT(v >= 0 && static_cast<std::size_t>(v) < from.size(), "set_mesh: triangle indices within the vertices");
  std::vector<float> source = to_floats(from);
  glBindVertexArray(m.mesh_vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.source_buffer);
  glBufferData(GL_ARRAY_BUFFER, bytes(source.size(), sizeof(float)), source.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, m.destination_buffer);
  glBufferData(GL_ARRAY_BUFFER, bytes(source.size(), sizeof(float)), nullptr, GL_DYNAMIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.index_buffer);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, bytes(triangles.size() * 3, sizeof(GLuint)), nullptr, GL_DYNAMIC_DRAW);
  glBindVertexArray(0);
  check_gl("uploading the mesh");
  m.from = from;
  m.triangles = triangles;
  m.index_count = 0;
  m.have_destination = false;
}

void WarpRenderer::set_destination(const std::vector<Vec2>& to) {
  Impl& m = *impl_;
  MIEN_ASSERT_EQ(to.size(), m.from.size(), "set_destination needs one vertex per set_mesh vertex");
  // Only triangles with a moved vertex are drawn: the others are the identity, and the
  // target already holds the source there (copied exactly, as the CPU warper copies
  // them), which is both faster and bit-exact whatever the filtering precision.
  std::vector<GLuint> indices;
  indices.reserve(m.triangles.size() * 3);
  for (const Triangle& t : m.triangles) {
    bool moved = false;
    for (int v : t) moved = moved || m.from[static_cast<std::size_t>(v)] != to[static_cast<std::size_t>(v)];
    if (moved)
      for (int v : t) indices.push_back(static_cast<GLuint>(v));
  }
  std::vector<float> destination = to_floats(to);
  glBindBuffer(GL_ARRAY_BUFFER, m.destination_buffer);
  glBufferSubData(GL_ARRAY_BUFFER, 0, bytes(destination.size(), sizeof(float)), destination.data());
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindVertexArray(m.mesh_vao);  // the element buffer binding lives in the VAO
  glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, bytes(indices.size(), sizeof(GLuint)), indices.data());
  glBindVertexArray(0);
  check_gl("updating the destination vertices");
  m.index_count = indices.size();
  m.have_destination = true;
}

void WarpRenderer::render() {
  Impl& m = *impl_;
  MIEN_ASSERT(m.width > 0, "set_source first");
  MIEN_ASSERT(m.have_destination, "set_mesh and set_destination first");
  StateScope scope;
  plain_draw_state();

  // Target = copy of the source (both hold image row 0 in their row 0).
  glBindFramebuffer(GL_READ_FRAMEBUFFER, m.source_framebuffer);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m.target_framebuffer);
  glBlitFramebuffer(0, 0, m.width, m.height, 0, 0, m.width, m.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  check_gl("copying the source into the warp target");

  // Image y = 0 maps to NDC y = -1, framebuffer row 0: the target holds the image top
  // row first, like the source texture and mien::Image. llvmpipe applies its top-left
  // fill rule with "top" = row 0 of a framebuffer object, so this is also the CPU
  // warper's top-left rule in image space (the fill-rule test holds us to it).
  glViewport(0, 0, m.width, m.height);
  glUseProgram(m.warp->id());
  glm::mat3 to_ndc(1.0f);
  to_ndc[0][0] = 2.0f / static_cast<float>(m.width);
  to_ndc[1][1] = 2.0f / static_cast<float>(m.height);
  to_ndc[2][0] = -1.0f;
  to_ndc[2][1] = -1.0f;
  glUniformMatrix3fv(m.warp->uniform("u_image_to_ndc"), 1, GL_FALSE, &to_ndc[0][0]);
  glUniform2f(m.warp->uniform("u_source_size"), static_cast<float>(m.width), static_cast<float>(m.height));
  glUniform1i(m.warp->uniform("u_source"), 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, m.source_texture);
  glBindSampler(0, 0);  // the texture's own state: linear, clamp to edge
  glBindVertexArray(m.mesh_vao);
  if (m.index_count > 0)
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(m.index_count), GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
  glUseProgram(0);
  check_gl("drawing the warp triangles");
  if (m.layer_width > 0) m.draw_layer();
}

void WarpRenderer::Impl::draw_layer() const {
  // Straight-alpha "over" on the colour channels only: the target's alpha (RGBA) or
  // the grey+alpha image's alpha (green of an RG8 target) is kept, as on the CPU.
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColorMask(GL_TRUE, channels == 2 ? GL_FALSE : GL_TRUE, GL_TRUE, GL_FALSE);
  glUseProgram(layer->id());
  glm::mat3 to_ndc(1.0f);
  to_ndc[0][0] = 2.0f / static_cast<float>(width);
  to_ndc[1][1] = 2.0f / static_cast<float>(height);
  to_ndc[2][0] = -1.0f;
  to_ndc[2][1] = -1.0f;
  glUniformMatrix3fv(layer->uniform("u_image_to_ndc"), 1, GL_FALSE, &to_ndc[0][0]);
  glUniform4f(layer->uniform("u_rect"), static_cast<float>(layer_x), static_cast<float>(layer_y),
              static_cast<float>(layer_width), static_cast<float>(layer_height));
  glUniform2i(layer->uniform("u_origin"), layer_x, layer_y);
  glUniform1i(layer->uniform("u_grey"), channels <= 2 ? 1 : 0);
  glUniform1i(layer->uniform("u_layer"), 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, layer_texture);
  glBindSampler(0, 0);
  glBindVertexArray(quad_vao);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindVertexArray(0);
  glUseProgram(0);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_BLEND);
  check_gl("drawing the mouth-interior layer");
}

void WarpRenderer::finish() const { glFinish(); }

Image WarpRenderer::read_back() const {
  const Impl& m = *impl_;
  MIEN_ASSERT(m.width > 0, "set_source first");
  StateScope scope;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, m.target_framebuffer);
  GLint old_alignment = 4;
  glGetIntegerv(GL_PACK_ALIGNMENT, &old_alignment);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // Row 0 of the target is image row 0, so GL's bottom-up rows are our top-down ones.
  Image image(m.width, m.height, m.channels);
  glReadPixels(0, 0, m.width, m.height, read_format(m.channels), GL_UNSIGNED_BYTE, image.pixels.data());
  glPixelStorei(GL_PACK_ALIGNMENT, old_alignment);
  check_gl("reading back the warped image");
  return image;
}

void WarpRenderer::Impl::draw_texture(GLuint texture, int grey_channels, const ViewTransform& view,
                                      bool smooth) const {
  MIEN_ASSERT(width > 0, "set_source first");
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glViewport(0, 0, view.view_width, view.view_height);
  glUseProgram(show->id());
  glm::mat3 to_ndc = view.image_to_ndc();
  glUniformMatrix3fv(show->uniform("u_image_to_ndc"), 1, GL_FALSE, &to_ndc[0][0]);
  glUniform2f(show->uniform("u_image_size"), static_cast<float>(width), static_cast<float>(height));
  glUniform1i(show->uniform("u_grey_channels"), grey_channels);
  glUniform1i(show->uniform("u_image"), 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture);
  glBindSampler(0, smooth ? linear_sampler : nearest_sampler);
  glBindVertexArray(quad_vao);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindVertexArray(0);
  glBindSampler(0, 0);
  glUseProgram(0);
  check_gl("drawing the image into the view");
}

void WarpRenderer::draw_result(const ViewTransform& view, bool smooth) const {
  impl_->draw_texture(impl_->target_texture, 0, view, smooth);  // swizzled already
}

void WarpRenderer::draw_source(const ViewTransform& view, bool smooth) const {
  impl_->draw_texture(impl_->source_texture, impl_->channels <= 2 ? impl_->channels : 0, view, smooth);
}

unsigned WarpRenderer::result_texture() const { return impl_->target_texture; }
int WarpRenderer::width() const { return impl_->width; }
int WarpRenderer::height() const { return impl_->height; }
int WarpRenderer::channels() const { return impl_->channels; }

}  // namespace mien::gl
