#pragma once
// An offscreen colour target the size of a view (an ImGui panel, a thumbnail, a test
// image): compose the warped image and its overlays into it, then show its texture.
// Needs a current GL 3.3 core context with functions loaded. No GL type here.

#include <memory>

#include <glm/vec4.hpp>

#include "gl/gl_error.h"
#include "mien/image.h"

namespace mien::gl {

class Canvas {
 public:
  Canvas();
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  /// (Re)allocates the target; cheap when the size is unchanged. Pixels >= 1 each.
  void resize(int width, int height);

  /// Binds the canvas as the draw framebuffer, sets the viewport to all of it and
  /// clears it to `background` (RGBA, 0..1). Remembers the framebuffer and viewport
  /// bound before, for end(). Needs resize() first (asserted).
  void begin(glm::vec4 background = {0.12f, 0.12f, 0.12f, 1.0f});
  /// Restores what begin() found.
  void end();

  /// The colour texture (a GLuint, RGBA8, rows bottom-up): with ImGui use
  /// ImGui::Image((ImTextureID)(intptr_t)id, size, ImVec2(0, 1), ImVec2(1, 0)).
  unsigned texture_id() const;
  /// The canvas as an RGBA Image, top row first (screenshots, tests).
  Image read_back() const;

  int width() const;
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mien::gl
