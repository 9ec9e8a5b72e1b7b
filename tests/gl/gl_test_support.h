#pragma once
// Helpers shared by the GL tests: one OSMesa context per test process, synthetic
// images and meshes, and the GPU-vs-CPU parity measurement.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "gl/osmesa_context.h"
#include "image_compare.h"
#include "mien/image.h"
#include "mien/mesh.h"
#include "mien/warp.h"
#include "test_common.h"

namespace mien::gl::test {

/// The test process's context, created on first use and made current on every call
/// (warp_image_headless makes its own context current). Failing to get one fails the
/// test: OSMesa is a declared dependency, not an optional one.
inline OsMesaContext& context() {
  static OsMesaContext* instance = [] {
    auto* c = new OsMesaContext();  // never destroyed: Mesa may tear down first at exit
    MESSAGE("GL context: " << c->description());
    return c;
  }();
  instance->make_current();
  return *instance;
}

/// Noise over gradients and a ring pattern: every pixel differs from its neighbours,
/// so any sampling difference shows. Deterministic in `seed`.
inline Image synthetic_image(int width, int height, int channels, unsigned seed) {
  Image image(width, height, channels);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> noise(-40, 40);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < channels; ++c) {
        double gradient = 255.0 * (c % 2 == 0 ? x / double(width) : y / double(height));
        double rings = 60.0 * std::sin((x * x + y * y) * (0.002 + 0.001 * c));
        int v = static_cast<int>(0.5 * gradient + 64 + rings) + noise(rng);
        image.at(x, y, c) = static_cast<std::uint8_t>(std::clamp(v, 0, 255));
      }
  return image;
}

/// A face-like mesh: `count` random landmarks in the middle of the image (at least
/// 3% of the image apart), then build_face_mesh's ring and border anchors.
inline Mesh random_face_mesh(int width, int height, std::mt19937& rng, int count = 30) {
  std::uniform_real_distribution<double> ux(0.3 * width, 0.7 * width), uy(0.3 * height, 0.7 * height);
  const double min_distance = 0.03 * std::min(width, height);
  Shape landmarks;
  while (static_cast<int>(landmarks.size()) < count) {
    Vec2 p{ux(rng), uy(rng)};
    bool far = std::all_of(landmarks.begin(), landmarks.end(),
                           [&](Vec2 q) { return glm::distance(p, q) >= min_distance; });
    if (far) landmarks.push_back(p);
  }
  return build_face_mesh(landmarks, width, height);
}

/// The mesh's vertices with each landmark moved by up to `fraction` of the image's
/// smaller side in a random direction, halved until no triangle folds over.
inline std::vector<Vec2> random_expression(const Mesh& mesh, int width, int height, std::mt19937& rng,
                                           double fraction = 0.025) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Vec2> offsets(mesh.landmark_count);
  for (Vec2& o : offsets) o = Vec2{unit(rng), unit(rng)} * (fraction * std::min(width, height));
  for (double scale = 1.0;; scale *= 0.5) {
    std::vector<Vec2> moved = mesh.vertices;
    for (std::size_t i = 0; i < mesh.landmark_count; ++i) moved[i] += scale * offsets[i];
    if (find_foldovers(mesh.triangles, mesh.vertices, moved).empty()) return moved;
  }
}

/// GPU against CPU, split into the warped area (pixels whose centre a triangle with a
/// moved vertex covers, by the CPU's own rasterizer) and the rest.
/// The GL-CPU parity bar every comparison of a warp holds: at least 99.9% of the
/// pixels within one grey level, none more than 2 levels apart.
inline constexpr double kMinPercentWithinOne = 99.9;
inline constexpr int kMaxDifference = 2;

struct Parity {
  std::size_t inside = 0;          ///< pixels in the warped area
  std::size_t exact = 0;           ///< of those, equal in every channel
  std::size_t within_one = 0;      ///< of those, every channel within 1 level
  std::size_t over_one = 0;        ///< of those, some channel more than 1 level apart
  int max_difference = 0;          ///< inside, over channels
  std::size_t outside = 0;
  std::size_t outside_unequal = 0;  ///< outside pixels that differ at all
  double percent_within_one() const { return inside ? 100.0 * static_cast<double>(within_one) / static_cast<double>(inside) : 100.0; }
};

/// `layer`, when given, marks pixels an overlay layer covers: they count as neither inside
/// nor outside (the layer's own parity check measures them), since a layer may reach past
/// the moved triangles (the expression texture's folds over a still forehead, say).
inline Parity measure_parity(const Image& gpu, const Image& cpu, const std::vector<Vec2>& from,
                             const std::vector<Vec2>& to, const std::vector<Triangle>& triangles,
                             const std::vector<std::uint8_t>* layer = nullptr) {
  REQUIRE(gpu.width == cpu.width);
  REQUIRE(gpu.height == cpu.height);
  REQUIRE(gpu.channels == cpu.channels);
  std::vector<std::uint8_t> warped(static_cast<std::size_t>(cpu.width) * cpu.height, 0);
  for (const Triangle& t : triangles) {
    if (from[t[0]] == to[t[0]] && from[t[1]] == to[t[1]] && from[t[2]] == to[t[2]]) continue;
    rasterize_triangle(to[t[0]], to[t[1]], to[t[2]], cpu.width, cpu.height,
                       [&](int x, int y) { warped[static_cast<std::size_t>(y) * cpu.width + x] = 1; });
  }
  auto is_warped = [&](int x, int y) { return warped[static_cast<std::size_t>(y) * cpu.width + x] != 0; };
  const mien::test::ImageDifference in = mien::test::compare_images(gpu, cpu, is_warped);
  auto under_layer = [&](int x, int y) { return layer && (*layer)[static_cast<std::size_t>(y) * cpu.width + x] != 0; };
  const mien::test::ImageDifference out = mien::test::compare_images(
      gpu, cpu, [&](int x, int y) { return !is_warped(x, y) && !under_layer(x, y); });
  Parity p;
  p.inside = in.pixels;
  p.exact = in.pixels - in.differing;
  p.within_one = in.within_one;
  p.over_one = in.pixels - in.within_one;
  p.max_difference = in.max;
  p.outside = out.pixels;
  p.outside_unequal = out.differing;
  return p;
}

using mien::test::first_difference;

/// |gpu - cpu| per channel scaled by 64 (so a 1-level difference is visible), for
/// looking at a failure.
inline Image difference_image(const Image& a, const Image& b) {
  Image d(a.width, a.height, a.channels);
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    d.pixels[i] = static_cast<std::uint8_t>(std::min(255, 64 * std::abs(a.pixels[i] - b.pixels[i])));
  return d;
}

}  // namespace mien::gl::test
