// The CPU warper and its rasterizer: exactness, coverage (fill rule), quality against
// a double-precision reference, channel counts, threads, fold-overs.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "mien/mesh.h"
#include "mien/warp.h"
#include "image_compare.h"
#include "test_common.h"
#include "core/synthetic_face.h"

namespace {

using mien::Image;
using mien::Triangle;
using mien::Vec2;

Image blank(int w, int h, int c, std::uint8_t fill) {
  Image im;
  im.width = w;
  im.height = h;
  im.channels = c;
  im.pixels.assign(static_cast<std::size_t>(w) * h * c, fill);
  return im;
}

/// Bilinear sample between texel centres with clamp-to-edge, in double.
double sample_bilinear(const Image& src, double x, double y, int c) {
  const double u = x - 0.5, v = y - 0.5;
  const double fu = std::floor(u), fv = std::floor(v);
  const double ax = u - fu, ay = v - fv;
  const auto texel = [&](double i, double j) {
    const int ii = static_cast<int>(std::clamp(i, 0.0, src.width - 1.0));
    const int jj = static_cast<int>(std::clamp(j, 0.0, src.height - 1.0));
    return static_cast<double>(src.at(ii, jj, c));
  };
  return (1 - ay) * ((1 - ax) * texel(fu, fv) + ax * texel(fu + 1, fv)) +
         ay * ((1 - ax) * texel(fu, fv + 1) + ax * texel(fu + 1, fv + 1));
}

std::uint8_t to_level(double value) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(value), 0L, 255L));
}

/// Reference warp: the same coverage (rasterize_triangle), but each covered centre is
/// mapped through barycentric coordinates in double and sampled in double.
Image reference_warp(const Image& src, const std::vector<Vec2>& from, const std::vector<Vec2>& to,
                     const std::vector<Triangle>& triangles) {
  Image dst = src;
  for (const Triangle& t : triangles) {
    const Vec2 a = to[t[0]], b = to[t[1]], c = to[t[2]];
    const double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (det == 0) continue;
    mien::rasterize_triangle(a, b, c, dst.width, dst.height, [&](int x, int y) {
      const Vec2 p{x + 0.5, y + 0.5};
      const double l1 = ((p.x - a.x) * (c.y - a.y) - (c.x - a.x) * (p.y - a.y)) / det;
      const double l2 = ((b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y)) / det;
      const Vec2 s = from[t[0]] + l1 * (from[t[1]] - from[t[0]]) + l2 * (from[t[2]] - from[t[0]]);
      for (int ch = 0; ch < src.channels; ++ch) dst.at(x, y, ch) = to_level(sample_bilinear(src, s.x, s.y, ch));
    });
  }
  return dst;
}

/// PSNR and largest difference against a reference (the tests' one comparer).
mien::test::ImageDifference compare(const Image& a, const Image& b) {
  REQUIRE(a.pixels.size() == b.pixels.size());
  return mien::test::compare_images(a, b);
}

/// How many triangles wrote each pixel.
std::vector<int> coverage_counts(const std::vector<Vec2>& v, const std::vector<Triangle>& triangles, int w, int h,
                                 bool alternate_winding = false) {
  std::vector<int> count(static_cast<std::size_t>(w) * h, 0);
  for (std::size_t k = 0; k < triangles.size(); ++k) {
    const Triangle& t = triangles[k];
    const Vec2 b = v[t[1]], c = v[t[2]];
    const bool swap = alternate_winding && k % 2 == 1;
    mien::rasterize_triangle(v[t[0]], swap ? c : b, swap ? b : c, w, h,
                             [&](int x, int y) { ++count[static_cast<std::size_t>(y) * w + x]; });
  }
  return count;
}

/// Expected coverage of a mesh whose hull is the rectangle [x0, x1] x [y0, y1]: the
/// top-left rule keeps centres on the left and top sides, drops right and bottom.
void check_rectangle_coverage(const std::vector<int>& count, int w, int h, double x0, double y0, double x1,
                              double y1) {
  int wrong = 0, first_x = -1, first_y = -1, first_count = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double cx = x + 0.5, cy = y + 0.5;
      const int expected = (cx >= x0 && cx < x1 && cy >= y0 && cy < y1) ? 1 : 0;
      const int got = count[static_cast<std::size_t>(y) * w + x];
      if (got != expected && wrong++ == 0) first_x = x, first_y = y, first_count = got;
    }
  INFO("first wrong pixel (" << first_x << ", " << first_y << ") written " << first_count << " times");
  CHECK(wrong == 0);
}

std::vector<Vec2> smile_vertices(const mien::Mesh& mesh, int w, int h, double strength) {
  return mien::moved_vertices(mesh, mien::test::smiling_face(w, h, strength));
}

}  // namespace

TEST_CASE("warp: the identity mesh gives back the input exactly") {
  for (int channels : {1, 3, 4}) {
    CAPTURE(channels);
    const Image src = mien::test::test_picture(301, 203, channels);
    const mien::Mesh mesh = mien::build_face_mesh(mien::test::neutral_face(301, 203), 301, 203);
    CHECK(mien::warp_image(src, mesh.vertices, mesh.vertices, mesh.triangles) == src);
    // Into a blank destination: the mesh must cover every pixel and copy it exactly.
    for (int threads : {1, 3, 0}) {
      Image dst = blank(301, 203, channels, 0);
      mien::warp_triangles(src, mesh.vertices, mesh.vertices, mesh.triangles, dst, {threads});
      CHECK(dst == src);
    }
  }
}

TEST_CASE("warp: an integer translation samples texel centres bit-exactly") {
  // Every vertex moves by (5, -3), so no triangle is still and each destination centre
  // maps exactly onto a source texel centre: bilinear must return that texel unchanged.
  const int w = 160, h = 120;
  const Image src = mien::test::test_picture(w, h, 3);
  const mien::Mesh mesh = mien::build_face_mesh(mien::test::neutral_face(w, h), w, h);
  std::vector<Vec2> to = mesh.vertices;
  for (Vec2& p : to) p += Vec2{5, -3};
  const Image dst = mien::warp_image(src, mesh.vertices, to, mesh.triangles);
  int wrong = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        const bool covered = x >= 5 && y < h - 3;
        const std::uint8_t expected = covered ? src.at(x - 5, y + 3, c) : src.at(x, y, c);
        wrong += dst.at(x, y, c) != expected;
      }
  CHECK(wrong == 0);
}

TEST_CASE("warp: an affine motion of all points matches the analytic affine warp within one grey level") {
  const int w = 320, h = 240;
  const Image src = mien::test::test_picture(w, h, 1);
  const mien::Mesh mesh = mien::build_face_mesh(mien::test::neutral_face(w, h), w, h);
  // T(p) = s R p + t: 7 degrees, 1.08 scale, a fractional shift.
  const double angle = 7.0 * 3.14159265358979 / 180.0, scale = 1.08;
  const double ca = scale * std::cos(angle), sa = scale * std::sin(angle);
  const Vec2 shift{-9.3, 4.7};
  std::vector<Vec2> to;
  for (const Vec2& p : mesh.vertices) to.push_back({ca * p.x - sa * p.y + shift.x, sa * p.x + ca * p.y + shift.y});
  const Image dst = mien::warp_image(src, mesh.vertices, to, mesh.triangles);

  int compared = 0, worst = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      // Inverse map of the centre: q = R^T (p - t) / s.
      const double px = x + 0.5 - shift.x, py = y + 0.5 - shift.y;
      const double qx = (ca * px + sa * py) / (scale * scale), qy = (-sa * px + ca * py) / (scale * scale);
      if (qx <= 1e-3 || qy <= 1e-3 || qx >= w - 1e-3 || qy >= h - 1e-3) continue;  // outside the moved mesh
      ++compared;
      worst = std::max(worst, std::abs(int(dst.at(x, y, 0)) - int(to_level(sample_bilinear(src, qx, qy, 0)))));
    }
  CHECK(compared > w * h * 3 / 4);
  CHECK(worst <= 1);
}

TEST_CASE("warp: flat-coloured triangles cover every pixel of their hull exactly once") {
  SUBCASE("the face mesh, neutral and smiling, odd image size") {
    const int w = 257, h = 193;
    const mien::Mesh mesh = mien::build_face_mesh(mien::test::neutral_face(w, h), w, h);
    check_rectangle_coverage(coverage_counts(mesh.vertices, mesh.triangles, w, h), w, h, 0, 0, w, h);
    check_rectangle_coverage(coverage_counts(smile_vertices(mesh, w, h, 2.0), mesh.triangles, w, h), w, h, 0, 0, w,
                             h);
  }
  SUBCASE("a lattice of vertices on pixel centres: shared edges run through centres") {
    // Squares of 4 pixels with vertices at centres; Delaunay picks diagonals through
    // centres; horizontal and vertical edges lie on rows and columns of centres.
    std::vector<Vec2> v;
    for (int j = 0; j <= 8; ++j)
      for (int i = 0; i <= 10; ++i) v.push_back({4 * i + 2.5, 4 * j + 3.5});
    const auto tris = mien::delaunay_triangulation(v);
    check_rectangle_coverage(coverage_counts(v, tris, 48, 40), 48, 40, 2.5, 3.5, 42.5, 35.5);
    check_rectangle_coverage(coverage_counts(v, tris, 48, 40, true), 48, 40, 2.5, 3.5, 42.5, 35.5);
  }
  SUBCASE("a fan of eight triangles around a pixel centre") {
    const std::vector<Vec2> v = {{10.5, 10.5}, {6.5, 6.5}, {10.5, 6.5}, {14.5, 6.5}, {14.5, 10.5},
                                 {14.5, 14.5}, {10.5, 14.5}, {6.5, 14.5}, {6.5, 10.5}};
    std::vector<Triangle> tris;
    for (int k = 1; k <= 8; ++k) tris.push_back({0, k, k % 8 + 1});
    check_rectangle_coverage(coverage_counts(v, tris, 20, 20), 20, 20, 6.5, 6.5, 14.5, 14.5);
  }
  SUBCASE("random vertices on the half-pixel grid, both windings") {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> gx(2, 119), gy(2, 99);
    std::vector<Vec2> v = {{0.5, 0.5}, {60.5, 0.5}, {60.5, 50.5}, {0.5, 50.5}};
    while (v.size() < 150) {
      const Vec2 p{gx(rng) * 0.5, gy(rng) * 0.5};
      if (std::find(v.begin(), v.end(), p) == v.end()) v.push_back(p);
    }
    const auto tris = mien::delaunay_triangulation(v);
    check_rectangle_coverage(coverage_counts(v, tris, 64, 56, true), 64, 56, 0.5, 0.5, 60.5, 50.5);
  }
  SUBCASE("random real-valued vertices, clipped by the image") {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> ux(-20.0, 90.0), uy(-20.0, 70.0);
    std::vector<Vec2> v = {{-20, -20}, {90, -20}, {90, 70}, {-20, 70}};
    for (int k = 0; k < 120; ++k) v.push_back({ux(rng), uy(rng)});
    const auto tris = mien::delaunay_triangulation(v);
    check_rectangle_coverage(coverage_counts(v, tris, 64, 48, true), 64, 48, -20, -20, 90, 70);
  }
}

TEST_CASE("warp: quality against a double-precision reference warp") {
  const int w = 512, h = 512;
  const Image src = mien::test::test_picture(w, h, 3);
  const mien::Mesh mesh = mien::build_face_mesh(mien::test::neutral_face(w, h), w, h);
  SUBCASE("a strong smile") {
    const auto to = smile_vertices(mesh, w, h, 2.5);
    const auto d = compare(mien::warp_image(src, mesh.vertices, to, mesh.triangles),
                                 reference_warp(src, mesh.vertices, to, mesh.triangles));
    MESSAGE("smile: PSNR " << d.psnr << " dB, max " << d.max);
    CHECK(d.psnr >= 60.0);
    CHECK(d.max <= 3);
  }
  SUBCASE("every vertex moved at random, anchors too (border clamping, magnification)") {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> jitter(-12.0, 12.0);
    std::vector<Vec2> to = mesh.vertices;
    for (Vec2& p : to) p += Vec2{jitter(rng), jitter(rng)};
    const auto d = compare(mien::warp_image(src, mesh.vertices, to, mesh.triangles),
                                 reference_warp(src, mesh.vertices, to, mesh.triangles));
    MESSAGE("random: PSNR " << d.psnr << " dB, max " << d.max);
    CHECK(d.psnr >= 60.0);
    CHECK(d.max <= 3);
  }
  SUBCASE("minification and rotation across the whole image") {
    std::vector<Vec2> to;
    for (const Vec2& p : mesh.vertices)
      to.push_back({256 + 0.55 * (p.x - 256) - 0.21 * (p.y - 256), 256 + 0.21 * (p.x - 256) + 0.55 * (p.y - 256)});
    const auto d = compare(mien::warp_image(src, mesh.vertices, to, mesh.triangles),
                                 reference_warp(src, mesh.vertices, to, mesh.triangles));
    MESSAGE("rotation: PSNR " << d.psnr << " dB, max " << d.max);
    CHECK(d.psnr >= 60.0);
    CHECK(d.max <= 3);
  }
}

TEST_CASE("warp: grey, RGB and RGBA warp each channel the same way") {
  const int w = 200, h = 150;
  const Image rgba = mien::test::test_picture(w, h, 4);
  const mien::Mesh mesh = mien::build_face_mesh(mien::test::neutral_face(w, h), w, h);
  const auto to = smile_vertices(mesh, w, h, 3.0);
  const Image warped_rgba = mien::warp_image(rgba, mesh.vertices, to, mesh.triangles);
  Image rgb = blank(w, h, 3, 0);
  std::vector<Image> grey(4, blank(w, h, 1, 0));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c) {
        grey[c].at(x, y, 0) = rgba.at(x, y, c);
        if (c < 3) rgb.at(x, y, c) = rgba.at(x, y, c);
      }
  const Image warped_rgb = mien::warp_image(rgb, mesh.vertices, to, mesh.triangles);
  CHECK(compare(warped_rgba, reference_warp(rgba, mesh.vertices, to, mesh.triangles)).max <= 3);
  CHECK(warped_rgba != rgba);
  int mismatches = 0;
  for (int c = 0; c < 4; ++c) {
    const Image warped_grey = mien::warp_image(grey[c], mesh.vertices, to, mesh.triangles);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        mismatches += warped_grey.at(x, y, 0) != warped_rgba.at(x, y, c);
        if (c < 3) mismatches += warped_rgb.at(x, y, c) != warped_rgba.at(x, y, c);
      }
  }
  CHECK(mismatches == 0);
}

TEST_CASE("warp: threads change nothing but the speed") {
  const int w = 300, h = 260;
  const Image src = mien::test::test_picture(w, h, 3);
  const mien::Mesh mesh = mien::build_face_mesh(mien::test::neutral_face(w, h), w, h);
  const auto to = smile_vertices(mesh, w, h, 2.0);
  const Image single = mien::warp_image(src, mesh.vertices, to, mesh.triangles, {1});
  CHECK(single != src);
  for (int threads : {2, 5, 0}) {
    CAPTURE(threads);
    CHECK(mien::warp_image(src, mesh.vertices, to, mesh.triangles, {threads}) == single);
  }
}

TEST_CASE("warp: pixels covered by no triangle keep the destination's content") {
  const Image src = mien::test::test_picture(40, 30, 3);
  Image dst = blank(40, 30, 3, 7);
  const std::vector<Vec2> v = {{10, 5}, {30, 8}, {18, 25}};
  mien::warp_triangles(src, v, v, {{0, 1, 2}}, dst);
  std::vector<char> inside(40 * 30, 0);
  mien::rasterize_triangle(v[0], v[1], v[2], 40, 30, [&](int x, int y) { inside[y * 40 + x] = 1; });
  int covered = 0, copied = 0, kept = 0;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      covered += inside[y * 40 + x];
      for (int c = 0; c < 3; ++c) {
        if (inside[y * 40 + x]) copied += dst.at(x, y, c) == src.at(x, y, c);
        else kept += dst.at(x, y, c) == 7;
      }
    }
  // The triangle's area is |(20*20 - 8*3)| / 2 = 188 pixels; coverage differs from the
  // area only along the edges.
  CHECK(std::abs(covered - 188) < 15);
  CHECK(copied == covered * 3);
  CHECK(kept == (40 * 30 - covered) * 3);
}

TEST_CASE("warp: fold-overs are found when a landmark crosses its neighbours") {
  const int w = 400, h = 400;
  const mien::Mesh mesh = mien::build_face_mesh(mien::test::neutral_face(w, h), w, h);
  CHECK(mien::find_foldovers(mesh.triangles, mesh.vertices, mesh.vertices).empty());
  CHECK(mien::find_foldovers(mesh.triangles, mesh.vertices, smile_vertices(mesh, w, h, 1.0)).empty());

  // Push the mouth's left corner (18) far to the right, past the right corner (22):
  // every triangle that has 18 as a vertex and lies left of it must flip.
  std::vector<Vec2> moved = mesh.vertices;
  moved[18] = mesh.vertices[22] + Vec2{20, 0};
  const auto folded = mien::find_foldovers(mesh.triangles, mesh.vertices, moved);
  REQUIRE(!folded.empty());
  for (int t : folded) {
    const Triangle& tri = mesh.triangles[t];
    CHECK((tri[0] == 18 || tri[1] == 18 || tri[2] == 18));
    CHECK(mien::signed_area(moved[tri[0]], moved[tri[1]], moved[tri[2]]) <= 0.0);
  }
  // ...and every triangle around 18 that did not flip is still counter-clockwise.
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    if (std::find(folded.begin(), folded.end(), int(t)) == folded.end()) {
      const Triangle& tri = mesh.triangles[t];
      CHECK(mien::signed_area(moved[tri[0]], moved[tri[1]], moved[tri[2]]) > 0.0);
    }

  // A triangle collapsed to a line counts as folded; one flat in the reference does not.
  const std::vector<Vec2> ref = {{0, 0}, {0, 10}, {10, 0}, {5, 5}};
  const std::vector<Triangle> tris = {{0, 1, 2}, {0, 3, 3}};
  const std::vector<Vec2> flat = {{0, 0}, {5, 5}, {10, 10}, {5, 5}};
  CHECK(mien::find_foldovers(tris, ref, flat) == std::vector<int>{0});
  // Reversed winding in the reference: the flip is judged against its own sign.
  const std::vector<Triangle> cw = {{0, 2, 1}};
  CHECK(mien::find_foldovers(cw, ref, ref).empty());
  CHECK(mien::find_foldovers(cw, ref, {{0, 0}, {0, 10}, {-10, 0}, {5, 5}}) == std::vector<int>{0});
}

TEST_CASE("warp: images one and two pixels wide, every channel count, clamped on all sides") {
  // The widths where the vector paths' 4-byte texel reads have the least room (a width
  // of 1 must take the one-pixel path); every sample is clamped somewhere.
  for (int width : {1, 2, 3, 9}) {
    for (int channels : {1, 2, 3, 4}) {
      CAPTURE(width);
      CAPTURE(channels);
      const int height = 40;
      const Image src = mien::test::test_picture(width, height, channels);
      const std::vector<Vec2> from = {{0, 0}, {double(width), 0}, {double(width), height}, {0, height}};
      // The destination quad stretches the source 7 times sideways, rotated a little.
      const std::vector<Vec2> to = {{-3, 1}, {7.0 * width + 2, -2}, {7.0 * width - 1, height + 3}, {1, height - 1}};
      const std::vector<Triangle> tris = {{0, 1, 2}, {0, 2, 3}};
      Image dst = blank(7 * width, height, channels, 0);
      Image expected = dst;
      mien::warp_triangles(src, from, to, tris, dst);
      // The reference on a source-sized canvas cannot hold the wider output: sample
      // it here directly, pixel by pixel, through the same coverage.
      for (const Triangle& t : tris) {
        const Vec2 a = to[t[0]], b = to[t[1]], c = to[t[2]];
        const double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        mien::rasterize_triangle(a, b, c, dst.width, dst.height, [&](int x, int y) {
          const Vec2 p{x + 0.5, y + 0.5};
          const double l1 = ((p.x - a.x) * (c.y - a.y) - (c.x - a.x) * (p.y - a.y)) / det;
          const double l2 = ((b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y)) / det;
          const Vec2 s = from[t[0]] + l1 * (from[t[1]] - from[t[0]]) + l2 * (from[t[2]] - from[t[0]]);
          for (int ch = 0; ch < channels; ++ch) expected.at(x, y, ch) = to_level(sample_bilinear(src, s.x, s.y, ch));
        });
      }
      CHECK(compare(dst, expected).max <= 1);
    }
  }
}
