#include "gl/overlay_renderer.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "gl/gl_check.h"
#include "gl/shader_program.h"
#include "mien/assert.h"

namespace mien::gl {
namespace {

struct OverlayVertex {
  float x, y;        // image pixels
  float r, g, b, a;  // colour
  float size;        // point diameter in view pixels (points only)
};

/// Collects triangles in image pixels; thickness is given in view pixels and
/// converted with the zoom, so lines look the same at any zoom.
class TriangleBatch {
 public:
  explicit TriangleBatch(double view_pixels_per_image_pixel) : scale_(1.0 / view_pixels_per_image_pixel) {}

  void triangle(Vec2 a, Vec2 b, Vec2 c, glm::vec4 colour) {
    for (Vec2 p : {a, b, c})
      vertices.push_back({static_cast<float>(p.x), static_cast<float>(p.y), colour.x, colour.y,
                          colour.z, colour.w, 0.0f});
  }

  /// A segment as a quad `width` view pixels wide.
  void segment(Vec2 a, Vec2 b, float width, glm::vec4 colour) {
    Vec2 d = b - a;
    double length = std::hypot(d.x, d.y);
    if (length <= 0.0) return;
    Vec2 normal = Vec2{-d.y, d.x} * (0.5 * width * scale_ / length);
    triangle(a - normal, b - normal, b + normal, colour);
    triangle(a - normal, b + normal, a + normal, colour);
  }

  /// Shaft plus a head whose size follows the line width (view pixels).
  void arrow(Vec2 tail, Vec2 head, float width, glm::vec4 colour) {
    Vec2 d = head - tail;
    double length = std::hypot(d.x, d.y);
    if (length <= 0.0) return;
    Vec2 along = d / length;
    Vec2 across{-along.y, along.x};
    double head_length = std::min(length, 4.0 * width * scale_);
    Vec2 base = head - along * head_length;
    segment(tail, base, width, colour);
    double half = 0.6 * head_length;
    triangle(base - across * half, head, base + across * half, colour);
  }

  std::vector<OverlayVertex> vertices;

 private:
  double scale_;
};

void upload(GLuint buffer, const std::vector<OverlayVertex>& vertices) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(OverlayVertex)),
               vertices.data(), GL_STREAM_DRAW);
}

}  // namespace

struct OverlayRenderer::Impl {
  std::unique_ptr<ShaderProgram> program;
  GLuint vao = 0, buffer = 0;
};

OverlayRenderer::OverlayRenderer() : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.program = make_program("overlay.vert", "overlay.frag", {"u_image_to_ndc", "u_points"});
  glGenVertexArrays(1, &m.vao);
  glGenBuffers(1, &m.buffer);
  glBindVertexArray(m.vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.buffer);
  const auto stride = static_cast<GLsizei>(sizeof(OverlayVertex));
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(OverlayVertex, x)));
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(OverlayVertex, r)));
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(OverlayVertex, size)));
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glEnableVertexAttribArray(2);
  glBindVertexArray(0);
  check_gl("creating the overlay renderer");
}

OverlayRenderer::~OverlayRenderer() {
  glDeleteVertexArrays(1, &impl_->vao);
  glDeleteBuffers(1, &impl_->buffer);
}

void OverlayRenderer::draw(const OverlayScene& scene, const OverlayOptions& options,
                           const ViewTransform& view) {
  Impl& m = *impl_;
  TriangleBatch batch(view.zoom);

  if (options.show_highlighted)
    for (int index : scene.highlighted_triangles) {
      MIEN_ASSERT(index >= 0 && static_cast<std::size_t>(index) < scene.triangles.size(),
                  "overlay: highlighted triangle index within the triangles");
      const Triangle& t = scene.triangles[static_cast<std::size_t>(index)];
      batch.triangle(scene.mesh_vertices.at(static_cast<std::size_t>(t[0])),
                     scene.mesh_vertices.at(static_cast<std::size_t>(t[1])),
                     scene.mesh_vertices.at(static_cast<std::size_t>(t[2])), options.highlight_colour);
    }

  if (options.show_edges) {
    // Each shared edge once: drawn twice it would look darker under alpha blending.
    std::set<std::pair<int, int>> edges;
    for (const Triangle& t : scene.triangles)
      for (int k = 0; k < 3; ++k) edges.insert(std::minmax(t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)]));
    for (auto [a, b] : edges) {
      MIEN_ASSERT(a >= 0 && static_cast<std::size_t>(b) < scene.mesh_vertices.size(),
                  "overlay: triangle vertex index within the mesh vertices");
      batch.segment(scene.mesh_vertices[static_cast<std::size_t>(a)],
                    scene.mesh_vertices[static_cast<std::size_t>(b)], options.line_width,
                    options.edge_colour);
    }
  }

  if (options.show_arrows) {
    MIEN_ASSERT_EQ(scene.arrow_to.size(), scene.arrow_from.size(), "overlay: one arrow end per arrow start");
    for (std::size_t i = 0; i < scene.arrow_from.size(); ++i)
      batch.arrow(scene.arrow_from[i], scene.arrow_to[i], options.line_width, options.arrow_colour);
  }

  std::vector<OverlayVertex> points;
  if (options.show_points) {
    MIEN_ASSERT(scene.selected < static_cast<int>(scene.points.size()), "overlay: selected point within the points");
    MIEN_ASSERT(scene.next < static_cast<int>(scene.points.size()), "overlay: next point within the points");
    auto add = [&](std::size_t i, glm::vec4 colour, float scale) {
      const Vec2& p = scene.points[i];
      points.push_back({static_cast<float>(p.x), static_cast<float>(p.y), colour.x, colour.y,
                        colour.z, colour.w, 2.0f * options.point_radius * scale});
    };
    for (std::size_t i = 0; i < scene.points.size(); ++i)
      if (static_cast<int>(i) != scene.selected && static_cast<int>(i) != scene.next)
        add(i, options.point_colour, 1.0f);
    // Highlighted points last, so they are on top of their neighbours.
    if (scene.next >= 0) add(static_cast<std::size_t>(scene.next), options.next_colour, 1.4f);
    if (scene.selected >= 0) add(static_cast<std::size_t>(scene.selected), options.selected_colour, 1.6f);
  }

  if (batch.vertices.empty() && points.empty()) return;
  glViewport(0, 0, view.view_width, view.view_height);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_PROGRAM_POINT_SIZE);
  glUseProgram(m.program->id());
  glm::mat3 to_ndc = view.image_to_ndc();
  glUniformMatrix3fv(m.program->uniform("u_image_to_ndc"), 1, GL_FALSE, &to_ndc[0][0]);
  glBindVertexArray(m.vao);
  if (!batch.vertices.empty()) {
    upload(m.buffer, batch.vertices);
    glUniform1i(m.program->uniform("u_points"), 0);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(batch.vertices.size()));
  }
  if (!points.empty()) {
    upload(m.buffer, points);
    glUniform1i(m.program->uniform("u_points"), 1);
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(points.size()));
  }
  glBindVertexArray(0);
  glUseProgram(0);
  glDisable(GL_PROGRAM_POINT_SIZE);
  glDisable(GL_BLEND);
  check_gl("drawing the overlays");
}

}  // namespace mien::gl
