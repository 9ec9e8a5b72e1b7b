#include "gl/view_transform.h"
#include "mien/assert.h"

#include <algorithm>

namespace mien::gl {

ViewTransform ViewTransform::identity(int image_width, int image_height) {
  MIEN_ASSERT(image_width > 0 && image_height > 0, "view transform: a positive image size");
  return ViewTransform{image_width, image_height, 1.0, {0.0, 0.0}};
}

ViewTransform ViewTransform::fit(int image_width, int image_height, int view_width,
                                 int view_height, double margin) {
  MIEN_ASSERT(image_width > 0 && image_height > 0 && view_width > 0 && view_height > 0,
              "view transform: positive image and view sizes");
  double free_w = std::max(1.0, view_width - 2.0 * margin);
  double free_h = std::max(1.0, view_height - 2.0 * margin);
  double zoom = std::min(free_w / image_width, free_h / image_height);
  Vec2 offset{(view_width - zoom * image_width) / 2.0, (view_height - zoom * image_height) / 2.0};
  return ViewTransform{view_width, view_height, zoom, offset};
}

ViewTransform ViewTransform::zoomed_about(Vec2 view_point, double factor) const {
  MIEN_ASSERT(factor > 0.0, "view transform: a positive zoom factor");
  ViewTransform t = *this;
  Vec2 image_point = view_to_image(view_point);
  t.zoom = zoom * factor;
  t.offset = view_point - t.zoom * image_point;
  return t;
}

glm::mat3 ViewTransform::image_to_ndc() const {
  // view = offset + zoom * image; ndc_x = 2 view_x / W - 1; ndc_y = 1 - 2 view_y / H.
  double sx = 2.0 * zoom / view_width;
  double sy = -2.0 * zoom / view_height;
  double tx = 2.0 * offset.x / view_width - 1.0;
  double ty = 1.0 - 2.0 * offset.y / view_height;
  glm::mat3 m(1.0f);  // column-major: m[column][row]
  m[0][0] = static_cast<float>(sx);
  m[1][1] = static_cast<float>(sy);
  m[2][0] = static_cast<float>(tx);
  m[2][1] = static_cast<float>(ty);
  return m;
}

}  // namespace mien::gl
