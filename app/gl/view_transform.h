#pragma once
// How image pixels map onto a view (the canvas or window area the image is shown in):
// a uniform zoom and an offset, no rotation. Pure math: no GL here, so the app can use
// it for mouse picking and tests can check it without a context.
//
// Frames:
//   image pixels  x right, y down, pixel (i, j) covers [i, i+1) x [j, j+1) (types.h)
//   view pixels   x right, y down, origin at the view's top-left corner, in
//                 framebuffer pixels of the target being drawn into
//   NDC           OpenGL clip space, y up: view top is NDC y = +1

#include <glm/mat3x3.hpp>

#include "mien/types.h"

namespace mien::gl {

struct ViewTransform {
  int view_width = 1;   ///< framebuffer pixels
  int view_height = 1;  ///< framebuffer pixels
  double zoom = 1.0;    ///< view pixels per image pixel
  Vec2 offset{0.0, 0.0};  ///< view-pixel position of the image's top-left corner (0, 0)

  /// The image drawn 1:1 filling a target of its own size (what the warp FBO uses).
  static ViewTransform identity(int image_width, int image_height);

  /// The whole image fitted inside the view, aspect kept, centred, with `margin` view
  /// pixels kept free on each side.
  static ViewTransform fit(int image_width, int image_height, int view_width, int view_height,
                           double margin = 0.0);

  /// Same transform with the zoom multiplied by `factor` about `view_point` (view
  /// pixels): the image point under it stays under it (mouse-wheel zoom).
  ViewTransform zoomed_about(Vec2 view_point, double factor) const;

  /// Image pixels -> view pixels.
  Vec2 image_to_view(Vec2 image_point) const { return offset + zoom * image_point; }

  /// View pixels -> image pixels (mouse picking).
  Vec2 view_to_image(Vec2 view_point) const { return (view_point - offset) / zoom; }

  /// The 3x3 matrix M with (ndc_x, ndc_y, 1) = M * (image_x, image_y, 1), column-major
  /// as GLSL expects; single precision because that is what the shaders get.
  glm::mat3 image_to_ndc() const;
};

}  // namespace mien::gl
