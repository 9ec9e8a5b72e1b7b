#pragma once
// The GPU warp: the source image as a texture, the mesh as textured
// triangles - positions from the destination (expressive) vertices, texture
// coordinates from the source (neutral) vertices - drawn into an offscreen framebuffer
// at the image's own resolution. The same code serves the GLFW window and OSMesa: it
// only needs a current OpenGL 3.3 core context whose functions were loaded
// (gl_loader.h; OsMesaContext does both).
//
// Pixel convention (matches the CPU warper, warp.h): destination pixel (i, j) is drawn
// when its centre (i+.5, j+.5) is inside a destination triangle (GL's fill rule: the
// target stores image row 0 in its row 0, where llvmpipe's top-left rule is the CPU's
// top-left rule in image space; tests/gl check it), the source is sampled bilinearly
// between texel centres with clamp-to-edge, and a pixel whose source point is a texel
// centre gets that texel exactly (so identity parts of the mesh copy the image).
// Pixels no triangle covers keep the source (the target starts as a copy of it).
//
// Typical use in the app (context current, functions loaded):
//   WarpRenderer warp;                       // compiles shaders/warp.{vert,frag}
//   warp.set_source(image);                  // once per image
//   warp.set_mesh(mesh.vertices, mesh.triangles);   // once per neutral annotation
//   warp.set_destination(expressive_vertices);      // per slider change
//   warp.set_layer(mouth_interior_layer(photo, rig, face));  // per slider change (may be empty)
//   warp.render();                           // into the offscreen target
//   canvas.begin(); warp.draw_result(view); overlay.draw(scene, options, view); canvas.end();
//   ImGui::Image((ImTextureID)(intptr_t)canvas.texture_id(), size, ImVec2(0, 1), ImVec2(1, 0));
// or, without zoom/pan and overlays, the result texture itself (rows top-first):
//   ImGui::Image((ImTextureID)(intptr_t)warp.result_texture(), size);
// Every GL object is released in the destructor, which needs the same context current.
// No GL type appears in this header.

#include <memory>
#include <vector>

#include "gl/gl_error.h"
#include "gl/view_transform.h"
#include "mien/image.h"
#include "mien/mesh.h"
#include "mien/synthesis.h"

namespace mien::gl {

class WarpRenderer {
 public:
  /// Compiles and links the warp and display programs (shaders/warp.vert, warp.frag,
  /// image.vert, image.frag; see shader_program.h for where they are read from).
  /// Throws GlFailure naming the shader file, GLSL version and log on failure.
  WarpRenderer();
  ~WarpRenderer();
  WarpRenderer(const WarpRenderer&) = delete;
  WarpRenderer& operator=(const WarpRenderer&) = delete;

  /// Uploads the image (1 to 4 channels, any size >= 1x1 up to GL_MAX_TEXTURE_SIZE)
  /// and sizes the offscreen target to it. Throws GlUnavailable when the size exceeds
  /// what the context supports or a GL call fails. Invalidates the last render.
  void set_source(const Image& source);

  /// set_source in steps, for an image whose upload takes longer than a frame (llvmpipe
  /// here: 100-240 ms for 1000x1000 and 2000x2000 on a loaded machine). begin_source
  /// allocates a texture of `source`'s size; each continue_source then does one step:
  /// uploads bands of rows for about `budget_ms` (at least one band), or, once all rows
  /// are in, allocates the new target, or, last, makes them the source and target as
  /// set_source would (true). Each step is one allocation at most. Until then the previous source
  /// stays drawn and warped. `source` must be the same image (size, channels, pixels)
  /// from begin to end; a begin_source while one is pending starts over.
  void begin_source(const Image& source);
  bool continue_source(const Image& source, double budget_ms);
  bool source_pending() const;

  /// The mesh topology and its source-side vertices (pixels in the source image).
  /// Triangle indices must be < from.size() (asserted).
  void set_mesh(const std::vector<Vec2>& from, const std::vector<Triangle>& triangles);

  /// The destination-side vertices (pixels), one per `from` vertex (asserted). Cheap:
  /// the position buffer and the list of moved triangles are updated. Call render().
  void set_destination(const std::vector<Vec2>& to);

  /// An RGBA layer in destination pixels drawn over the warped triangles by render()
  /// (the mouth interior, synthesis.h), blended as composite_layer blends it on the
  /// CPU: straight alpha, a grey target gets the layer's luma, the target's own alpha
  /// (or grey+alpha's alpha) is kept. An empty layer draws nothing (the default). The
  /// layer is uploaded as a texture here; it may hang over the image's edges. Keeps
  /// until the next set_layer or set_source.
  void set_layer(const ImageLayer& layer);

  /// Draws: target = exact copy of the source, then every triangle with a moved vertex
  /// (unmoved ones are the identity: the copy already holds them, as on the CPU), then
  /// the layer if one is set. Needs
  /// set_source, set_mesh and
  /// set_destination first (asserted). Does not wait for the GPU (read_back does;
  /// benchmarks call finish()). Restores the framebuffer binding and viewport it found.
  void render();

  /// Waits until every GL command issued so far has completed (glFinish).
  void finish() const;

  /// The last render as an Image with the source's size and channel count (top row
  /// first, like every mien::Image). Throws GlFailure on a GL error.
  Image read_back() const;

  /// Draws the last render into the currently bound framebuffer with `view`
  /// (sets the viewport to view.view_width x view_height). `smooth` = bilinear when
  /// scaled, else nearest (pixels stay visible when zoomed in).
  void draw_result(const ViewTransform& view, bool smooth = false) const;

  /// Same for the unwarped source (e.g. while annotating the neutral face).
  void draw_source(const ViewTransform& view, bool smooth = false) const;

  /// The offscreen target's colour texture (a GLuint; RGBA8, or R8/RG8 sampled as grey
  /// (+ alpha) for 1/2-channel sources). Texture row 0 is the image's top row (like the source
  /// texture), so with ImGui the default uvs are right:
  /// ImGui::Image((ImTextureID)(intptr_t)id, size).
  unsigned result_texture() const;

  int width() const;    ///< of the source and target, pixels (0 before set_source)
  int height() const;
  int channels() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mien::gl
