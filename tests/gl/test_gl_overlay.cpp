// The view transform (pure math), the canvas, showing the warp result scaled, and the
// overlays: each layer lands where its image-pixel coordinates say and is toggled
// independently.

#include <doctest/doctest.h>

#include "gl/canvas.h"
#include "gl/overlay_renderer.h"
#include "gl/view_transform.h"
#include "gl/warp_renderer.h"
#include "gl_test_support.h"

namespace mien::gl {
namespace {

TEST_CASE("ViewTransform: fit, zoom about a point, inverse, NDC corners") {
  ViewTransform fit = ViewTransform::fit(200, 100, 400, 400, 10.0);
  CHECK(fit.zoom == doctest::Approx(1.9));  // (400 - 20) / 200
  CHECK(fit.image_to_view({0, 0}).x == doctest::Approx(10.0));
  CHECK(fit.image_to_view({200, 100}).y == doctest::Approx(200.0 + 95.0));  // centred vertically
  Vec2 back = fit.view_to_image(fit.image_to_view({37.25, 80.5}));
  CHECK(back.x == doctest::Approx(37.25));
  CHECK(back.y == doctest::Approx(80.5));

  ViewTransform zoomed = fit.zoomed_about({123.0, 77.0}, 3.0);
  CHECK(zoomed.zoom == doctest::Approx(5.7));
  Vec2 under = fit.view_to_image({123.0, 77.0});
  CHECK(zoomed.image_to_view(under).x == doctest::Approx(123.0));
  CHECK(zoomed.image_to_view(under).y == doctest::Approx(77.0));

  ViewTransform one = ViewTransform::identity(64, 32);
  glm::mat3 m = one.image_to_ndc();
  glm::vec3 top_left = m * glm::vec3(0, 0, 1), bottom_right = m * glm::vec3(64, 32, 1);
  CHECK(top_left.x == doctest::Approx(-1.0));
  CHECK(top_left.y == doctest::Approx(1.0));  // view top is NDC +1
  CHECK(bottom_right.x == doctest::Approx(1.0));
  CHECK(bottom_right.y == doctest::Approx(-1.0));
}

/// RGBA of canvas pixel (x, y).
glm::ivec4 pixel(const Image& canvas, int x, int y) {
  return {canvas.at(x, y, 0), canvas.at(x, y, 1), canvas.at(x, y, 2), canvas.at(x, y, 3)};
}

TEST_CASE("draw_result: 1:1 into a canvas reproduces the warp, zoomed 2x each pixel is a 2x2 block") {
  test::context();
  const int w = 37, h = 23;
  Image source = test::synthetic_image(w, h, 3, 5);
  WarpRenderer warp;
  warp.set_source(source);
  std::vector<Vec2> from = {{0, 0}, {w, 0}, {w, h}, {0, h}, {18.0, 11.0}};
  std::vector<Vec2> to = from;
  to[4] = {20.3, 9.6};
  std::vector<Triangle> triangles = {{4, 0, 1}, {4, 1, 2}, {4, 2, 3}, {4, 3, 0}};
  warp.set_mesh(from, triangles);
  warp.set_destination(to);
  warp.render();
  Image warped = warp.read_back();

  Canvas canvas;
  canvas.resize(w, h);
  canvas.begin();
  warp.draw_result(ViewTransform::identity(w, h));
  canvas.end();
  CHECK(canvas.read_back() == convert_channels(warped, 4));

  canvas.resize(2 * w, 2 * h);
  ViewTransform zoom2 = ViewTransform::fit(w, h, 2 * w, 2 * h);
  REQUIRE(zoom2.zoom == 2.0);
  canvas.begin();
  warp.draw_result(zoom2);  // nearest: blocks
  canvas.end();
  Image big = canvas.read_back();
  std::size_t mismatches = 0;
  for (int y = 0; y < 2 * h; ++y)
    for (int x = 0; x < 2 * w; ++x)
      for (int c = 0; c < 3; ++c)
        if (big.at(x, y, c) != warped.at(x / 2, y / 2, c)) ++mismatches;
  CHECK(mismatches == 0);

  canvas.resize(w, h);
  canvas.begin();
  warp.draw_source(ViewTransform::identity(w, h));
  canvas.end();
  CHECK(canvas.read_back() == convert_channels(source, 4));
}

TEST_CASE("grey and grey+alpha images show as grey, both as the source and as the result") {
  test::context();
  const int w = 19, h = 11;
  for (int channels : {1, 2}) {
    CAPTURE(channels);
    Image source = test::synthetic_image(w, h, channels, 9);
    WarpRenderer warp;
    warp.set_source(source);
    std::vector<Vec2> corners = {{0, 0}, {w, 0}, {w, h}, {0, h}};
    warp.set_mesh(corners, {{0, 1, 2}, {0, 2, 3}});
    warp.set_destination(corners);
    warp.render();
    Canvas canvas;
    canvas.resize(w, h);
    for (bool result : {false, true}) {
      CAPTURE(result);
      canvas.begin();
      if (result) warp.draw_result(ViewTransform::identity(w, h));
      else warp.draw_source(ViewTransform::identity(w, h));
      canvas.end();
      Image shown = canvas.read_back();
      std::size_t wrong = 0;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          int grey = source.at(x, y, 0), alpha = channels == 2 ? source.at(x, y, 1) : 255;
          if (pixel(shown, x, y) != glm::ivec4(grey, grey, grey, alpha)) ++wrong;
        }
      CHECK(wrong == 0);
    }
  }
}

TEST_CASE("overlays: points, the selected and next point, edges, arrows, highlights, each toggled") {
  test::context();
  const int size = 100;
  ViewTransform view = ViewTransform::identity(size, size);
  OverlayScene scene;
  scene.points = {{20.5, 20.5}, {80.5, 20.5}, {50.5, 80.5}};
  scene.mesh_vertices = scene.points;
  scene.triangles = {{0, 1, 2}};
  scene.arrow_from = {{10.5, 50.5}};
  scene.arrow_to = {{40.5, 50.5}};
  scene.highlighted_triangles = {0};

  OverlayOptions none;
  none.show_points = none.show_edges = none.show_arrows = none.show_highlighted = false;
  const glm::ivec4 background{0, 0, 0, 255};

  OverlayRenderer overlay;
  Canvas canvas;
  canvas.resize(size, size);
  auto draw = [&](const OverlayOptions& options, glm::vec4 clear = {0, 0, 0, 1}) {
    canvas.begin(clear);
    overlay.draw(scene, options, view);
    canvas.end();
    return canvas.read_back();
  };
  auto as_bytes = [](glm::vec4 c) { return glm::ivec4(glm::round(c * 255.0f)); };

  Image nothing = draw(none);
  CHECK(pixel(nothing, 20, 20) == background);
  CHECK(pixel(nothing, 50, 40) == background);

  OverlayOptions points = none;
  points.show_points = true;
  points.point_colour = {0, 0, 1, 1};  // colours that are exact bytes
  points.selected_colour = {1, 1, 0, 1};
  points.next_colour = {1, 0, 1, 1};
  scene.selected = 1;
  scene.next = 2;
  const glm::vec4 white{1, 1, 1, 1};
  const glm::ivec4 white_bytes{255, 255, 255, 255};
  Image dots = draw(points, white);
  CHECK(pixel(dots, 20, 20) == as_bytes(points.point_colour));
  CHECK(pixel(dots, 80, 20) == as_bytes(points.selected_colour));
  CHECK(pixel(dots, 50, 80) == as_bytes(points.next_colour));
  CHECK(pixel(dots, 20, 30) == white_bytes);  // beyond the radius
  CHECK(pixel(dots, 50, 20) == white_bytes);  // no edges drawn
  // The selected disc is larger (1.6 x radius 4 = 6.4): 5 pixels out is its dark rim,
  // while the plain disc (radius 4) ends before.
  CHECK(pixel(dots, 80 + 5, 20) == glm::ivec4(0, 0, 0, 255));
  CHECK(pixel(dots, 20 + 5, 20) == white_bytes);

  OverlayOptions edges = none;
  edges.show_edges = true;
  edges.edge_colour = {1, 1, 1, 1};
  Image lines = draw(edges);
  CHECK(pixel(lines, 50, 20) == glm::ivec4(255, 255, 255, 255));  // on edge 0-1
  CHECK(pixel(lines, 50, 40) == background);                      // inside, not an edge
  CHECK(pixel(lines, 20, 20) == glm::ivec4(255, 255, 255, 255));  // a corner, no disc drawn

  OverlayOptions arrows = none;
  arrows.show_arrows = true;
  arrows.arrow_colour = {0, 1, 0, 1};
  Image arrow = draw(arrows);
  CHECK(pixel(arrow, 20, 50) == glm::ivec4(0, 255, 0, 255));  // shaft
  CHECK(pixel(arrow, 38, 50) == glm::ivec4(0, 255, 0, 255));  // head
  CHECK(pixel(arrow, 45, 50) == background);                  // beyond the head
  CHECK(pixel(arrow, 20, 56) == background);                  // beside the shaft

  OverlayOptions highlight = none;
  highlight.show_highlighted = true;
  highlight.highlight_colour = {1, 0, 0, 0.5f};
  Image filled = draw(highlight);
  glm::ivec4 inside = pixel(filled, 50, 40);
  CHECK(inside.x == doctest::Approx(128).epsilon(0.02));  // half red over black
  CHECK(inside.y == 0);
  CHECK(pixel(filled, 10, 90) == background);
}

}  // namespace
}  // namespace mien::gl
