// GPU warp (OSMesa) against the CPU warper: the parity bounds the README states, measured.
//
// Tolerances and why:
//  - warped area: >= 99.9% of pixels within 1 level per channel, none more than 2.
//    llvmpipe's bilinear filter weighs with 8-bit fractions, the CPU with 12-bit ones,
//    and GL interpolates texture coordinates in single precision: a sample can land on
//    the other side of a rounding boundary.
//  - outside the warped area: exactly equal. There the mesh is the identity, every
//    sample is a texel centre and both paths return the texel itself.

#include <doctest/doctest.h>

#include <iomanip>
#include <random>

#include "gl/headless_warp.h"
#include "gl/warp_renderer.h"
#include "gl_test_support.h"
#include "mien/annotation.h"
#include "mien/face_set.h"
#include "mien/warp.h"

namespace mien::gl {
namespace {

using test::Parity;

using test::kMaxDifference;
using test::kMinPercentWithinOne;

/// Sums of several cases, for the closing figures.
struct ParityTotals {
  std::size_t cases = 0, inside = 0, exact = 0, within_one = 0, over_one = 0, outside = 0, outside_unequal = 0;
  int max_difference = 0;
  double worst_percent = 100.0;
  void add(const Parity& p) {
    ++cases;
    inside += p.inside;
    exact += p.exact;
    within_one += p.within_one;
    over_one += p.over_one;
    outside += p.outside;
    outside_unequal += p.outside_unequal;
    max_difference = std::max(max_difference, p.max_difference);
    worst_percent = std::min(worst_percent, p.percent_within_one());
  }
  void report(const std::string& what) const {
    auto percent = [&](std::size_t n) { return inside ? 100.0 * static_cast<double>(n) / static_cast<double>(inside) : 100.0; };
    MESSAGE(std::setprecision(6) << what << ": " << cases << " cases, warped pixels " << inside
                 << ", exactly equal " << percent(exact) << "%, within 1 level " << percent(within_one)
                 << "% (worst case " << worst_percent
                 << "%), more than 1 level: " << over_one << ", max difference " << max_difference
                 << "; outside pixels " << outside << ", unequal " << outside_unequal);
  }
};

/// Warps on both paths, checks the bounds, saves the images when they fail.
Parity check_parity(const std::string& name, const Image& source, const std::vector<Vec2>& from,
                    const std::vector<Vec2>& to, const std::vector<Triangle>& triangles) {
  Image cpu = warp_image(source, from, to, triangles);
  Image gpu = warp_image_headless(source, from, to, triangles);
  Parity p = test::measure_parity(gpu, cpu, from, to, triangles);
  INFO(name << " (" << source.width << "x" << source.height << "x" << source.channels << "): warped "
            << p.inside << " px, within 1: " << p.percent_within_one() << "%, >1: " << p.over_one
            << ", max " << p.max_difference << ", outside unequal " << p.outside_unequal << " of "
            << p.outside);
  bool ok = p.percent_within_one() >= kMinPercentWithinOne && p.max_difference <= kMaxDifference &&
            p.outside_unequal == 0;
  if (!ok) {
    auto dir = mien::test::temp_dir("gl-parity");
    std::string stem = name;
    std::replace(stem.begin(), stem.end(), ' ', '_');
    save_png(dir / (stem + "-gpu.png"), gpu);
    save_png(dir / (stem + "-cpu.png"), cpu);
    save_png(dir / (stem + "-diff.png"), test::difference_image(gpu, cpu));
    MESSAGE("parity failed; images in " << dir.string());
  }
  CHECK(p.percent_within_one() >= kMinPercentWithinOne);
  CHECK(p.max_difference <= kMaxDifference);
  CHECK(p.outside_unequal == 0);
  CHECK(p.inside > 0);  // the case really warped something
  return p;
}

TEST_CASE("GL warp with an identity mesh copies the image bit for bit") {
  test::context();
  for (int channels : {1, 2, 3, 4})
    for (auto [w, h] : {std::pair{1, 1}, {3, 5}, {7, 2}, {257, 129}, {640, 480}}) {
      CAPTURE(channels);
      CAPTURE(w);
      CAPTURE(h);
      Image source = test::synthetic_image(w, h, channels, static_cast<unsigned>(w * 31 + h));
      // A fan from an off-centre point to the corners: four triangles, whole image.
      std::vector<Vec2> vertices = {{w * 0.4, h * 0.6}, {0, 0}, {w, 0}, {w, h}, {0, h}};
      std::vector<Triangle> triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}};
      Image gpu = warp_image_headless(source, vertices, vertices, triangles);
      INFO(test::first_difference(gpu, source));
      CHECK(gpu == source);
    }
}

TEST_CASE("GL warp of a whole-pixel translation returns the source texels exactly") {
  // Every sample is a texel centre: bilinear must give the texel, not a 255/256 blend.
  test::context();
  for (int channels : {1, 3, 4})
    for (auto [dx, dy] : {std::pair{3, 2}, {-5, 1}, {0, -7}}) {
      CAPTURE(channels);
      CAPTURE(dx);
      CAPTURE(dy);
      const int w = 173, h = 96;
      Image source = test::synthetic_image(w, h, channels, 3);
      std::vector<Vec2> from = {{20, 10}, {150, 12}, {140, 80}, {25, 90}};
      std::vector<Vec2> to;
      for (Vec2 p : from) to.push_back(p + Vec2{dx, dy});
      std::vector<Triangle> triangles = {{0, 1, 2}, {0, 2, 3}};
      Image cpu = warp_image(source, from, to, triangles);
      Image gpu = warp_image_headless(source, from, to, triangles);
      INFO(test::first_difference(gpu, cpu));
      CHECK(gpu == cpu);
    }
}

TEST_CASE("GL warp matches the CPU warper on 24 seeded random expressive meshes") {
  test::context();
  const std::pair<int, int> sizes[] = {{64, 48}, {257, 129}, {512, 512}, {333, 555}, {800, 600}, {1024, 768}};
  ParityTotals totals;
  for (unsigned seed = 1; seed <= 24; ++seed) {
    std::mt19937 rng(seed);
    auto [w, h] = sizes[seed % std::size(sizes)];
    int channels = seed % 3 == 0 ? 1 : seed % 3 == 1 ? 3 : 4;
    Image source = test::synthetic_image(w, h, channels, seed);
    Mesh mesh = test::random_face_mesh(w, h, rng);
    // Larger displacements every fourth case: strong stretching and shrinking.
    std::vector<Vec2> to = test::random_expression(mesh, w, h, rng, seed % 4 == 0 ? 0.08 : 0.025);
    totals.add(check_parity("random seed " + std::to_string(seed), source, mesh.vertices, to, mesh.triangles));
  }
  totals.report("random meshes");
}

TEST_CASE("GL warp matches the CPU warper on the bundled face") {
  test::context();
  auto image_path = mien::test::assets() / "faces" / "astronaut.png";
  auto annotation_path = mien::test::assets() / "faces" / "astronaut.fcp.json";
  if (!std::filesystem::exists(image_path) || !std::filesystem::exists(annotation_path)) {
    FAIL_CHECK("bundled face " << image_path.string() << " is absent: the assets are part of the repository");
    return;
  }
  Image source = load_image(image_path);
  Annotation face = read_annotation(annotation_path);
  REQUIRE(face.complete());
  Mesh mesh = build_face_mesh(face.points, source.width, source.height);
  ParityTotals totals;
  for (unsigned seed = 100; seed < 106; ++seed) {
    std::mt19937 rng(seed);
    std::vector<Vec2> to = test::random_expression(mesh, source.width, source.height, rng, 0.02);
    totals.add(check_parity("bundled face seed " + std::to_string(seed), source, mesh.vertices, to,
                            mesh.triangles));
  }
  totals.report("bundled face");
}

TEST_CASE("GL warp matches the CPU warper on the London faces (neutral -> smile, dlib)") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  test::context();
  FaceSet london = FaceSet::load(*data / "london");
  auto pairs = london.pairs("dlib");
  REQUIRE(!pairs.empty());
  ParityTotals totals;
  std::size_t with_foldovers = 0;
  for (const FacePair& pair : pairs) {
    Image source = load_image(london.image_path(*pair.neutral));
    Mesh mesh = build_face_mesh(pair.neutral->points, source.width, source.height);
    std::vector<Vec2> to = moved_vertices(mesh, pair.expressive->points);
    if (!find_foldovers(mesh.triangles, mesh.vertices, to).empty()) ++with_foldovers;
    totals.add(check_parity("london " + pair.neutral->subject, source, mesh.vertices, to, mesh.triangles));
  }
  totals.report("London faces");
  MESSAGE("London faces with fold-overs (drawn in triangle order by both paths): " << with_foldovers);
}

TEST_CASE("GL fill rule: pixel centres on shared edges go to the same triangle as on the CPU") {
  test::context();
  // Source: green background on the left (what the destination starts as), then a red
  // and a blue zone. Destination: a fan whose edges run exactly through pixel centres
  // (horizontal, vertical and diagonal); its triangles alternately sample red and blue,
  // so the output shows which triangle took each centre.
  const int w = 64, h = 17;
  Image source(w, h, 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t rgb[3] = {0, 200, 0};
      if (x >= 24 && x < 44) rgb[0] = 220, rgb[1] = 0;
      if (x >= 44) rgb[1] = 0, rgb[2] = 220;
      for (int c = 0; c < 3; ++c) source.at(x, y, c) = rgb[c];
    }
  const Vec2 centre{8.5, 8.5};
  const Vec2 ring[8] = {{0.5, 0.5}, {8.5, 0.5}, {16.5, 0.5}, {16.5, 8.5},
                        {16.5, 16.5}, {8.5, 16.5}, {0.5, 16.5}, {0.5, 8.5}};
  std::vector<Vec2> from, to;
  std::vector<Triangle> triangles;
  for (int k = 0; k < 8; ++k) {
    const double zone_x = k % 2 == 0 ? 30.0 : 50.0;  // red or blue, far from zone borders
    int base = static_cast<int>(to.size());
    to.insert(to.end(), {centre, ring[k], ring[(k + 1) % 8]});
    from.insert(from.end(), {Vec2{zone_x, 4.0}, Vec2{zone_x + 4.0, 8.0}, Vec2{zone_x, 12.0}});
    triangles.push_back({base, base + 1, base + 2});
  }
  Image cpu = warp_image(source, from, to, triangles);
  Image gpu = warp_image_headless(source, from, to, triangles);
  std::size_t differing = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (cpu.at(x, y, 0) != gpu.at(x, y, 0) || cpu.at(x, y, 2) != gpu.at(x, y, 2)) {
        ++differing;
        MESSAGE("pixel (" << x << ", " << y << ") cpu " << int(cpu.at(x, y, 0)) << "," << int(cpu.at(x, y, 2))
                          << " gpu " << int(gpu.at(x, y, 0)) << "," << int(gpu.at(x, y, 2)));
      }
  CHECK(differing == 0);
}

TEST_CASE("WarpRenderer: one upload, many destinations, each like a fresh headless warp") {
  test::context();
  const int w = 301, h = 211;
  Image source = test::synthetic_image(w, h, 3, 7);
  std::mt19937 rng(7);
  Mesh mesh = test::random_face_mesh(w, h, rng);
  WarpRenderer renderer;
  renderer.set_source(source);
  renderer.set_mesh(mesh.vertices, mesh.triangles);
  CHECK(renderer.width() == w);
  CHECK(renderer.height() == h);
  CHECK(renderer.channels() == 3);
  CHECK(renderer.result_texture() != 0u);
  for (int frame = 0; frame < 3; ++frame) {
    std::vector<Vec2> to = test::random_expression(mesh, w, h, rng);
    renderer.set_destination(to);
    renderer.render();
    Image frame_image = renderer.read_back();
    REQUIRE(frame_image.width == w);
    REQUIRE(frame_image.height == h);
    REQUIRE(frame_image.channels == 3);
    Image fresh = warp_image_headless(source, mesh.vertices, to, mesh.triangles);
    test::context();  // the headless warp made its own context current
    CHECK(frame_image == fresh);
  }
}


TEST_CASE("WarpRenderer: a source uploaded in steps keeps the old one until its last step, then warps like set_source") {
  test::context();
  const Image old_source = test::synthetic_image(100, 80, 3, 11);
  // 300 x 700 RGB: 900-byte rows, bands of 291 rows (256 KB), so three band steps.
  const Image next = test::synthetic_image(300, 700, 3, 12);
  auto identity = [](int w, int h) {
    Mesh m;
    m.vertices = {{w * 0.4, h * 0.6}, {0, 0}, {static_cast<double>(w), 0}, {static_cast<double>(w), static_cast<double>(h)}, {0, static_cast<double>(h)}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}};
    return m;
  };
  WarpRenderer renderer;
  renderer.set_source(old_source);
  const Mesh small = identity(100, 80);
  renderer.set_mesh(small.vertices, small.triangles);
  renderer.set_destination(small.vertices);
  CHECK_FALSE(renderer.source_pending());

  renderer.begin_source(next);
  CHECK(renderer.source_pending());
  int steps = 0;
  bool done = false;
  while (!done && steps < 20) {
    done = renderer.continue_source(next, 0.0);  // a zero budget: one band a step
    ++steps;
    if (!done) {
      // The old source is still the one drawn and warped.
      CHECK(renderer.width() == 100);
      renderer.render();
      CHECK(renderer.read_back() == old_source);
    }
  }
  CHECK(done);
  CHECK(steps == 5);  // three bands, the target's allocation, the swap
  CHECK_FALSE(renderer.source_pending());
  CHECK(renderer.width() == 300);
  CHECK(renderer.height() == 700);
  CHECK(renderer.channels() == 3);

  std::mt19937 rng(5);
  const Mesh mesh = test::random_face_mesh(300, 700, rng);
  const std::vector<Vec2> to = test::random_expression(mesh, 300, 700, rng);
  renderer.set_mesh(mesh.vertices, mesh.triangles);
  renderer.set_destination(to);
  renderer.render();
  const Image staged = renderer.read_back();
  const Image fresh = warp_image_headless(next, mesh.vertices, to, mesh.triangles);
  test::context();
  CHECK(staged == fresh);

  // A begin while one is pending starts over; set_source replaces a pending one.
  renderer.begin_source(old_source);
  CHECK_FALSE(renderer.continue_source(old_source, 0.0));
  renderer.begin_source(next);
  CHECK_FALSE(renderer.continue_source(next, 0.0));
  CHECK(renderer.width() == 300);
  renderer.set_source(old_source);
  CHECK_FALSE(renderer.source_pending());
  CHECK(renderer.width() == 100);
}

}  // namespace
}  // namespace mien::gl
