#pragma once
// Overlays drawn over the warped (or neutral) image, in image pixel coordinates mapped
// through the same ViewTransform as the image: the FCPs as discs (the selected point
// and the "next" point to place highlighted), the mesh edges, displacement arrows
// (neutral -> expressive) and highlighted triangles (fold-overs). Each is toggled
// independently. Sizes are in view pixels, so they stay readable at any zoom.
// Needs a current GL 3.3 core context with functions loaded. No GL type here.

#include <memory>
#include <vector>

#include <glm/vec4.hpp>

#include "gl/gl_error.h"
#include "gl/view_transform.h"
#include "mien/mesh.h"

namespace mien::gl {

/// What to draw; every coordinate in image pixels.
struct OverlayScene {
  std::vector<Vec2> points;                 ///< FCPs (or any landmarks), schema order
  int selected = -1;                        ///< index into points, -1 = none
  int next = -1;                            ///< index of the next point to place, -1 = none
  std::vector<Vec2> mesh_vertices;          ///< for edges and highlighted triangles
  std::vector<Triangle> triangles;
  std::vector<int> highlighted_triangles;   ///< indices into triangles (e.g. fold-overs)
  std::vector<Vec2> arrow_from;             ///< displacement arrows: tails (neutral)
  std::vector<Vec2> arrow_to;               ///< heads (expressive), same size as arrow_from
};

struct OverlayOptions {
  bool show_points = true;
  bool show_edges = false;
  bool show_arrows = false;
  bool show_highlighted = true;
  float point_radius = 4.0f;   ///< view pixels
  float line_width = 1.5f;     ///< view pixels
  glm::vec4 point_colour{0.15f, 0.85f, 1.0f, 1.0f};
  glm::vec4 selected_colour{1.0f, 0.85f, 0.1f, 1.0f};
  glm::vec4 next_colour{1.0f, 0.3f, 0.9f, 1.0f};
  glm::vec4 edge_colour{1.0f, 1.0f, 1.0f, 0.45f};
  glm::vec4 arrow_colour{0.3f, 1.0f, 0.3f, 0.9f};
  glm::vec4 highlight_colour{1.0f, 0.1f, 0.1f, 0.35f};
};

class OverlayRenderer {
 public:
  /// Compiles shaders/overlay.vert and overlay.frag; GlFailure on failure (file and log).
  OverlayRenderer();
  ~OverlayRenderer();
  OverlayRenderer(const OverlayRenderer&) = delete;
  OverlayRenderer& operator=(const OverlayRenderer&) = delete;

  /// Draws the enabled layers (highlighted triangles, edges, arrows, points, in that
  /// order, alpha-blended) into the currently bound framebuffer, viewport set to
  /// view.view_width x view_height. Indices out of range are asserted.
  void draw(const OverlayScene& scene, const OverlayOptions& options, const ViewTransform& view);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mien::gl
