// Frame time of the GPU warp under OSMesa/llvmpipe, beside the CPU warper, at 512²,
// 1024² and 2048² (RGB). A "frame" is what a slider move costs: new destination
// vertices, the warp drawn, glFinish (and, for the CLI path, the read back).
// The source is uploaded once, as in the app.
//
// llvmpipe's thread count is fixed when the context is made; compare
//   ./mien_bench_gl                      (llvmpipe default: one thread per core)
//   LP_NUM_THREADS=1 ./mien_bench_gl
// The CPU rows do not depend on LP_NUM_THREADS.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <map>
#include <memory>
#include <random>

#include "gl/canvas.h"
#include "gl/osmesa_context.h"
#include "gl/overlay_renderer.h"
#include "gl/warp_renderer.h"
#include "mien/mesh.h"
#include "mien/model.h"
#include "mien/paths.h"
#include "mien/synthesis.h"
#include "mien/warp.h"
#include "../tests/core/synthetic_face.h"

namespace {

using namespace mien;

gl::OsMesaContext& context() {
  static auto* c = new gl::OsMesaContext();  // never destroyed (Mesa may go first at exit)
  return *c;
}

/// Gradients plus noise, so neither path meets flat colour.
Image test_image(int size) {
  Image image(size, size, 3);
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> noise(0, 60);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      for (int c = 0; c < 3; ++c)
        image.at(x, y, c) = static_cast<std::uint8_t>((x * 97 / size + y * 61 / size) * (c + 1) % 196 + noise(rng));
  return image;
}

/// A face-sized mesh: 30 landmarks on a jittered grid in the middle 40% of the image,
/// then build_face_mesh's ring and border; and two expressions (landmarks moved by up
/// to 2% of the size) that frames alternate between, so every frame uploads new
/// vertices.
struct Scene {
  Image image;
  Mesh mesh;
  std::vector<Vec2> expressions[2];
};

const Scene& scene(int size) {
  static std::map<int, std::unique_ptr<Scene>> cache;
  auto& slot = cache[size];
  if (slot) return *slot;
  slot = std::make_unique<Scene>();
  Scene& s = *slot;
  s.image = test_image(size);
  std::mt19937 rng(static_cast<unsigned>(size));
  std::uniform_real_distribution<double> jitter(-0.3, 0.3), move(-1.0, 1.0);
  Shape landmarks;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 5; ++i)
      landmarks.push_back(Vec2{0.3 + 0.4 * (i + 0.5 + jitter(rng)) / 5, 0.3 + 0.4 * (j + 0.5 + jitter(rng)) / 6} *
                          static_cast<double>(size));
  s.mesh = build_face_mesh(landmarks, size, size);
  for (auto& e : s.expressions) {
    e = s.mesh.vertices;
    for (std::size_t k = 0; k < s.mesh.landmark_count; ++k) e[k] += Vec2{move(rng), move(rng)} * (0.02 * size);
  }
  return s;
}

/// CPU time of the whole process (llvmpipe's worker threads included), seconds.
double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// On this shared machine wall time depends on everyone else's load; the process's
/// CPU time per frame (all threads) is the steadier measure of the work itself.
class ProcessCpu {
 public:
  explicit ProcessCpu(benchmark::State& state) : state_(state), start_(process_cpu_seconds()) {}
  ~ProcessCpu() {
    double per_frame = (process_cpu_seconds() - start_) / static_cast<double>(std::max<benchmark::IterationCount>(1, state_.iterations()));
    state_.counters["proc_cpu_ms"] = 1e3 * per_frame;
  }

 private:
  benchmark::State& state_;
  double start_;
};

void set_size_counters(benchmark::State& state, int size) {
  state.counters["Mpixel/s"] = benchmark::Counter(static_cast<double>(size) * size * static_cast<double>(state.iterations()) / 1e6,
                                                  benchmark::Counter::kIsRate);
  const char* lp = std::getenv("LP_NUM_THREADS");
  state.SetLabel(std::string("LP_NUM_THREADS=") + (lp ? lp : "default"));
}

/// New vertices + draw + glFinish: the app's frame (the result stays on the GPU).
void BM_GlWarpFrame(benchmark::State& state) {
  context().make_current();
  const int size = static_cast<int>(state.range(0));
  const Scene& s = scene(size);
  gl::WarpRenderer warp;
  warp.set_source(s.image);
  warp.set_mesh(s.mesh.vertices, s.mesh.triangles);
  int frame = 0;
  ProcessCpu cpu(state);
  for (auto _ : state) {
    warp.set_destination(s.expressions[frame++ % 2]);
    warp.render();
    warp.finish();
  }
  set_size_counters(state, size);
}

/// The app's slider-to-pixels step in either warp mode on the synthetic London-mean face:
/// the model's expression, the rig's moved vertices (the smooth field or the paper's
/// mesh), new destination vertices, draw, glFinish. range(1): 0 triangles, 1 smooth.
void BM_GlSliderFrame(benchmark::State& state) {
  context().make_current();
  const int size = static_cast<int>(state.range(0));
  const WarpMode mode = state.range(1) ? WarpMode::smooth : WarpMode::triangles;
  const Image image = test_image(size);
  const FaceRig rig = build_face_rig(mien::test::neutral_face(size, size), size, size, {mode, true});
  const auto model = load_model(asset_path("models/additive.json"));
  const EmotionVector settings[2] = {{0, 0, 0, 0.3, 1.0, 0}, {0.8, 0, 0, 0, 0.6, 0}};
  gl::WarpRenderer warp;
  warp.set_source(image);
  warp.set_mesh(rig.mesh.vertices, rig.mesh.triangles);
  int frame = 0;
  ProcessCpu cpu(state);
  for (auto _ : state) {
    const SynthesizedFace face = synthesize_face(rig, *model, settings[frame++ % 2]);
    warp.set_destination(face.moved);
    warp.render();
    warp.finish();
  }
  set_size_counters(state, size);
  state.counters["triangles"] = static_cast<double>(rig.mesh.triangles.size());
}

/// Same plus glReadPixels into a mien::Image: the CLI's `--backend gl` path per image.
void BM_GlWarpFrameReadback(benchmark::State& state) {
  context().make_current();
  const int size = static_cast<int>(state.range(0));
  const Scene& s = scene(size);
  gl::WarpRenderer warp;
  warp.set_source(s.image);
  warp.set_mesh(s.mesh.vertices, s.mesh.triangles);
  int frame = 0;
  ProcessCpu cpu(state);
  for (auto _ : state) {
    warp.set_destination(s.expressions[frame++ % 2]);
    warp.render();
    Image out = warp.read_back();
    benchmark::DoNotOptimize(out.pixels.data());
  }
  set_size_counters(state, size);
}

/// A full slider-to-screen update in the app: warp, then show it fitted in a
/// 1280x800 canvas with points and mesh edges over it, glFinish. range(1): 1 = the
/// image shown with bilinear filtering, 0 = nearest.
void BM_GlWarpAndShow(benchmark::State& state) {
  context().make_current();
  const int size = static_cast<int>(state.range(0));
  const Scene& s = scene(size);
  gl::WarpRenderer warp;
  gl::OverlayRenderer overlay;
  gl::Canvas canvas;
  canvas.resize(1280, 800);
  warp.set_source(s.image);
  warp.set_mesh(s.mesh.vertices, s.mesh.triangles);
  gl::ViewTransform view = gl::ViewTransform::fit(size, size, 1280, 800);
  gl::OverlayScene overlay_scene;
  overlay_scene.mesh_vertices = s.expressions[0];
  overlay_scene.triangles = s.mesh.triangles;
  overlay_scene.points.assign(s.expressions[0].begin(), s.expressions[0].begin() + 30);
  gl::OverlayOptions options;
  options.show_edges = true;
  int frame = 0;
  ProcessCpu cpu(state);
  for (auto _ : state) {
    warp.set_destination(s.expressions[frame++ % 2]);
    warp.render();
    canvas.begin();
    warp.draw_result(view, state.range(1) != 0);
    overlay.draw(overlay_scene, options, view);
    canvas.end();
    warp.finish();
  }
  set_size_counters(state, size);
}

/// Uploading the source texture (once per photo, not per frame).
void BM_GlUpload(benchmark::State& state) {
  context().make_current();
  const int size = static_cast<int>(state.range(0));
  const Scene& s = scene(size);
  gl::WarpRenderer warp;
  ProcessCpu cpu(state);
  for (auto _ : state) {
    warp.set_source(s.image);
    warp.finish();
  }
  set_size_counters(state, size);
}

/// What the first `--backend gl` warp of a process pays before drawing: an OSMesa
/// context and the warp programs compiled (llvmpipe JIT-compiles shaders at first draw,
/// so one small warp is included).
void BM_GlStartup(benchmark::State& state) {
  Image tiny(8, 8, 3, 100);
  std::vector<Vec2> from = {{0, 0}, {8, 0}, {8, 8}, {0, 8}, {4, 4}}, to = from;
  to[4] = {4.5, 3.5};
  const std::vector<Triangle> triangles = {{4, 0, 1}, {4, 1, 2}, {4, 2, 3}, {4, 3, 0}};
  ProcessCpu cpu(state);
  for (auto _ : state) {
    gl::OsMesaContext fresh;
    gl::WarpRenderer warp;
    warp.set_source(tiny);
    warp.set_mesh(from, triangles);
    warp.set_destination(to);
    warp.render();
    Image out = warp.read_back();
    benchmark::DoNotOptimize(out.pixels.data());
  }
  context().make_current();
}

/// The CPU warper (core warp.h): copy of the source + scanline warp. range(1) threads
/// (0 = hardware concurrency).
void BM_CpuWarp(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  const Scene& s = scene(size);
  WarpOptions options;
  options.threads = static_cast<int>(state.range(1));
  int frame = 0;
  ProcessCpu cpu(state);
  for (auto _ : state) {
    Image out = warp_image(s.image, s.mesh.vertices, s.expressions[frame++ % 2], s.mesh.triangles, options);
    benchmark::DoNotOptimize(out.pixels.data());
  }
  set_size_counters(state, size);
  state.SetLabel(options.threads == 1 ? "1 thread" : "hardware threads");
}

}  // namespace

BENCHMARK(BM_GlWarpFrame)->Arg(512)->Arg(1024)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_GlSliderFrame)->ArgsProduct({{1024}, {0, 1}})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_GlWarpFrameReadback)->Arg(512)->Arg(1024)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_GlWarpAndShow)->Args({1024, 0})->Args({1024, 1})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_GlStartup)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_GlUpload)->Arg(512)->Arg(1024)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CpuWarp)->ArgsProduct({{512, 1024, 2048}, {1, 0}})->Unit(benchmark::kMillisecond)->UseRealTime();
