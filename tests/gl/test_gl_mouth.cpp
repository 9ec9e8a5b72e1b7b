// The layer over the warp (overlay_layer: the expression texture with the mouth interior
// over it) on the GPU (WarpRenderer::set_layer, warp_image_headless with a layer)
// against the CPU's render_face (warp + composite_layer).
//
// Tolerances and why: the warp's parity bar (test_gl_warp.cpp: >= 99.9% of warped
// pixels within 1 level, none over 2), now with the layer's pixels included and also
// counted on their own. The layer adds one rounding on each side: the CPU blends with
// round((s*a + d*(255-a)) / 255), llvmpipe's 8-bit blend approximates the division by
// 255 with shifts; a pure blend (identity warp) must agree within 1 level everywhere,
// and the alpha channel the layer does not touch must be equal.

#include <doctest/doctest.h>

#include <iomanip>

#include "core/synthetic_face.h"
#include "gl/headless_warp.h"
#include "gl/warp_renderer.h"
#include "gl_test_support.h"
#include "mien/annotation.h"
#include "mien/defaults.h"
#include "mien/face_set.h"
#include "mien/model.h"
#include "mien/paths.h"
#include "mien/synthesis.h"
#include "mien/warp.h"

namespace mien::gl {
namespace {

using test::kMaxDifference;
using test::kMinPercentWithinOne;

/// A layer with every alpha from 0 to 255 and noisy colours, deterministic in `seed`.
ImageLayer noisy_layer(int width, int height, int x, int y, unsigned seed) {
  ImageLayer layer{Image(width, height, 4), x, y};
  std::uint32_t state = seed * 2654435761u + 1;
  for (auto& v : layer.rgba.pixels) {
    state ^= state << 13, state ^= state >> 17, state ^= state << 5;
    v = static_cast<std::uint8_t>(state >> 24);
  }
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) layer.rgba.at(i, j, 3) = static_cast<std::uint8_t>((i * 7 + j * 13) % 256);
  return layer;
}

/// Pixels the layer draws on (alpha > 0, inside the image).
std::vector<std::uint8_t> layer_mask(const ImageLayer& layer, int width, int height) {
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(width) * height, 0);
  for (int j = 0; j < layer.rgba.height; ++j)
    for (int i = 0; i < layer.rgba.width; ++i) {
      const int x = layer.x + i, y = layer.y + j;
      if (x >= 0 && y >= 0 && x < width && y < height && layer.rgba.at(i, j, 3) > 0)
        mask[static_cast<std::size_t>(y) * width + x] = 1;
    }
  return mask;
}

struct LayerParity {
  std::size_t pixels = 0, within_one = 0;
  int max_difference = 0;
  double percent() const { return pixels ? 100.0 * double(within_one) / double(pixels) : 100.0; }
};

LayerParity measure_layer(const Image& gpu, const Image& cpu, const std::vector<std::uint8_t>& mask) {
  LayerParity p;
  for (int y = 0; y < cpu.height; ++y)
    for (int x = 0; x < cpu.width; ++x) {
      if (!mask[static_cast<std::size_t>(y) * cpu.width + x]) continue;
      int d = 0;
      for (int c = 0; c < cpu.channels; ++c) d = std::max(d, std::abs(gpu.at(x, y, c) - cpu.at(x, y, c)));
      ++p.pixels;
      p.within_one += d <= 1;
      p.max_difference = std::max(p.max_difference, d);
    }
  return p;
}

TEST_CASE("GL layer: blended over the image like composite_layer, within 1 level, alpha kept") {
  test::context();
  for (int channels : {1, 2, 3, 4}) {
    CAPTURE(channels);
    const int w = 97, h = 61;
    const Image source = test::synthetic_image(w, h, channels, 11);
    // Identity mesh: only the layer changes pixels. The layer hangs over the left and
    // bottom edges (clipped on both paths).
    const std::vector<Vec2> vertices = {{0, 0}, {double(w), 0}, {double(w), double(h)}, {0, double(h)}};
    const std::vector<Triangle> triangles = {{0, 1, 2}, {0, 2, 3}};
    const ImageLayer layer = noisy_layer(64, 40, -5, 30, static_cast<unsigned>(channels));
    Image cpu = source;
    composite_layer(cpu, layer);
    const Image gpu = warp_image_headless(source, vertices, vertices, triangles, layer);
    REQUIRE(gpu.channels == channels);
    int max_difference = 0;
    std::size_t changed = 0, alpha_unequal = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < channels; ++c) {
          const bool alpha = (channels == 2 && c == 1) || (channels == 4 && c == 3);
          const int d = std::abs(gpu.at(x, y, c) - cpu.at(x, y, c));
          if (alpha) alpha_unequal += d != 0 || gpu.at(x, y, c) != source.at(x, y, c);
          else max_difference = std::max(max_difference, d);
          changed += cpu.at(x, y, c) != source.at(x, y, c);
        }
    CHECK(changed > 1000);  // the layer really drew
    CHECK(max_difference <= 1);
    CHECK(alpha_unequal == 0);
    // Outside the layer's box the image is untouched on both paths.
    CHECK(gpu.at(w - 1, 0, 0) == source.at(w - 1, 0, 0));
  }
}

TEST_CASE("GL layer: an empty layer draws nothing, the renderer forgets a layer with a new source") {
  test::context();
  const Image source = test::synthetic_image(80, 60, 3, 5);
  const std::vector<Vec2> vertices = {{0, 0}, {80, 0}, {80, 60}, {0, 60}};
  const std::vector<Triangle> triangles = {{0, 1, 2}, {0, 2, 3}};
  CHECK(warp_image_headless(source, vertices, vertices, triangles, ImageLayer{}) == source);
  WarpRenderer renderer;
  renderer.set_source(source);
  renderer.set_mesh(vertices, triangles);
  renderer.set_destination(vertices);
  renderer.set_layer(noisy_layer(20, 20, 10, 10, 3));
  renderer.render();
  CHECK(renderer.read_back() != source);
  renderer.set_source(source);
  renderer.render();
  CHECK(renderer.read_back() == source);
}

TEST_CASE("GL mouth interior matches the CPU on London faces (surprised, fear, happy, opened jaw)") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  test::context();
  const FaceSet london = FaceSet::load(*data / "london");
  const auto model = load_model(asset_path(kDefaultModel));
  struct Case {
    const char* name;
    EmotionVector emotion;
    double jaw = 0;  ///< > 0: mien::test::open_jaw instead of the model
  };
  const Case cases[] = {{"surprised=1", {0, 0, 0, 0, 1, 0}},
                        {"fear=1", {0, 0, 0, 1, 0, 0}},
                        {"happy=1", {1, 0, 0, 0, 0, 0}},
                        {"jaw opened", {}, 0.12}};
  const auto pairs = london.pairs("dlib");
  REQUIRE(pairs.size() == 69);
  for (const Case& c : cases) {
    std::size_t warped = 0, within = 0, with_layer = 0, folded = 0;
    LayerParity mouth_total;
    int worst = 0;
    // Every third subject: 23 faces per expression keeps the test near a second a case.
    for (std::size_t k = 0; k < pairs.size(); k += 3) {
      const FacePair& pair = pairs[k];
      const Image photo = load_image(london.image_path(*pair.neutral));
      const FaceRig rig = build_face_rig(pair.neutral->points, photo.width, photo.height);
      const SynthesizedFace face = c.jaw > 0 ? deform_face(rig, mien::test::open_jaw(pair.neutral->points, c.jaw))
                                             : synthesize_face(rig, *model, c.emotion);
      if (!face.foldovers.empty()) {
        // The explicit shape drops the lower lip onto the chin's triangles on 7 of 23
        // faces (the model's expressions on none, today); where folded triangles overlap,
        // the two paths may pick different ones along shared edges (up to 61 levels
        // measured): the warp's matter (reported to the user), not the layer's.
        ++folded;
        continue;
      }
      const ImageLayer layer = overlay_layer(photo, rig, face);
      with_layer += !layer.empty();
      const Image cpu = render_face(photo, rig, face);
      const Image gpu = warp_image_headless(photo, rig.mesh.vertices, face.moved, rig.mesh.triangles, layer);
      const std::vector<std::uint8_t> covered = layer_mask(layer, photo.width, photo.height);
      // Pixels under the layer are the layer check's (within 1 level); every other pixel
      // outside the moved triangles must be the photo's, bit for bit.
      const test::Parity p = test::measure_parity(gpu, cpu, rig.mesh.vertices, face.moved, rig.mesh.triangles, &covered);
      const LayerParity m = measure_layer(gpu, cpu, covered);
      INFO(std::string(c.name) << ", subject " << pair.neutral->subject << ": warped within 1: " << p.percent_within_one()
                  << "%, max " << p.max_difference << "; mouth " << m.pixels << " px, within 1: " << m.percent()
                  << "%, max " << m.max_difference);
      CHECK(p.percent_within_one() >= kMinPercentWithinOne);
      CHECK(p.max_difference <= kMaxDifference);
      CHECK(p.outside_unequal == 0);
      CHECK(m.max_difference <= kMaxDifference);
      warped += p.inside;
      within += p.within_one;
      mouth_total.pixels += m.pixels;
      mouth_total.within_one += m.within_one;
      worst = std::max({worst, p.max_difference, m.max_difference});
    }
    CHECK(mouth_total.percent() >= kMinPercentWithinOne);
    CHECK(with_layer + folded == (pairs.size() + 2) / 3);  // every measured face opens
    CHECK(with_layer >= 10);  // most faces really open (and do not fold)
    MESSAGE(std::setprecision(6) << std::string(c.name) << ": " << with_layer << " faces with a mouth layer ("
                                 << folded << " skipped for fold-overs); warped pixels "
                                 << warped << ", within 1 level " << 100.0 * double(within) / double(warped)
                                 << "%; mouth-layer pixels " << mouth_total.pixels << ", within 1 level "
                                 << mouth_total.percent() << "%; max difference " << worst);
  }
}

TEST_CASE("GL expression texture matches the CPU on London faces (every emotion at 1)") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  test::context();
  const FaceSet london = FaceSet::load(*data / "london");
  const auto model = load_model(asset_path(kDefaultModel));
  const auto pairs = london.pairs("dlib");
  REQUIRE(pairs.size() == 69);
  for (std::size_t e = 0; e < kEmotionCount; ++e) {
    EmotionVector emotion{};
    emotion[e] = 1.0;
    LayerParity total;
    int worst = 0;
    std::size_t faces = 0;
    // Every sixth subject: 12 faces per emotion.
    for (std::size_t k = 0; k < pairs.size(); k += 6) {
      const FacePair& pair = pairs[k];
      const Image photo = load_image(london.image_path(*pair.neutral));
      const FaceRig rig = build_face_rig(pair.neutral->points, photo.width, photo.height);
      const SynthesizedFace face = synthesize_face(rig, *model, emotion);
      REQUIRE(face.foldovers.empty());  // test_plausible_range: none on any London face
      const ImageLayer texture = expression_texture_layer(photo, rig, face);
      REQUIRE_FALSE(texture.empty());
      const ImageLayer layer = overlay_layer(photo, rig, face);
      const Image cpu = render_face(photo, rig, face);
      const Image gpu = warp_image_headless(photo, rig.mesh.vertices, face.moved, rig.mesh.triangles, layer);
      const test::Parity p = test::measure_parity(gpu, cpu, rig.mesh.vertices, face.moved, rig.mesh.triangles);
      const LayerParity m = measure_layer(gpu, cpu, layer_mask(texture, photo.width, photo.height));
      INFO(kEmotionNames[e] << ", subject " << pair.neutral->subject << ": texture " << m.pixels
                            << " px, within 1: " << m.percent() << "%, max " << m.max_difference);
      CHECK(p.percent_within_one() >= kMinPercentWithinOne);
      CHECK(p.max_difference <= kMaxDifference);
      CHECK(m.max_difference <= kMaxDifference);
      total.pixels += m.pixels;
      total.within_one += m.within_one;
      worst = std::max({worst, p.max_difference, m.max_difference});
      ++faces;
    }
    CHECK(faces == 12);
    CHECK(total.pixels > 12 * 500);  // the texture really draws on every face
    CHECK(total.percent() >= kMinPercentWithinOne);
    MESSAGE(std::setprecision(6) << kEmotionNames[e] << "=1: texture pixels " << total.pixels << " on " << faces
                                 << " faces, within 1 level " << total.percent() << "%; max difference " << worst);
  }
}

TEST_CASE("GL mouth interior matches the CPU on the astronaut, colour and grey") {
  test::context();
  for (int channels : {3, 1}) {
    CAPTURE(channels);
    const Image photo = load_image(asset_path("faces/astronaut.png"), channels);
    const Shape neutral = read_annotation(asset_path("faces/astronaut.fcp.json")).points;
    const FaceRig rig = build_face_rig(neutral, photo.width, photo.height);
    const SynthesizedFace face = deform_face(rig, mien::test::open_jaw(neutral, 0.25));
    const ImageLayer layer = overlay_layer(photo, rig, face);
    REQUIRE_FALSE(layer.empty());
    const Image cpu = render_face(photo, rig, face);
    const Image gpu = warp_image_headless(photo, rig.mesh.vertices, face.moved, rig.mesh.triangles, layer);
    const test::Parity p = test::measure_parity(gpu, cpu, rig.mesh.vertices, face.moved, rig.mesh.triangles);
    const LayerParity m = measure_layer(gpu, cpu, layer_mask(layer, photo.width, photo.height));
    CHECK(p.percent_within_one() >= kMinPercentWithinOne);
    CHECK(p.max_difference <= kMaxDifference);
    CHECK(m.pixels > 1000);
    CHECK(m.percent() >= kMinPercentWithinOne);
    CHECK(m.max_difference <= kMaxDifference);
  }
}

}  // namespace
}  // namespace mien::gl
