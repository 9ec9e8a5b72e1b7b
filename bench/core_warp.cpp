// CPU warp speed: a 90-triangle FCP30 face mesh, neutral -> smile, RGB, at 512^2,
// 1024^2 and 2048^2; single-threaded and with every hardware thread. The "moving"
// variants move every vertex (anchors too), so no triangle can be copied unchanged.

#include <memory>

#include <benchmark/benchmark.h>

#include "mien/model.h"
#include "mien/paths.h"
#include "mien/synthesis.h"
#include "mien/warp.h"
#include "warp_fixture.h"

namespace {

void run_warp(benchmark::State& state, const mien::bench::WarpInput& in, int threads) {
  mien::Image dst = in.source;
  for (auto _ : state) {
    mien::warp_triangles(in.source, in.from, in.to, in.mesh.triangles, dst, {threads});
    benchmark::DoNotOptimize(dst.pixels.data());
    benchmark::ClobberMemory();
  }
  state.counters["triangles"] = static_cast<double>(in.mesh.triangles.size());
  state.SetItemsProcessed(state.iterations() * in.source.width * in.source.height);
}

void BM_warp_face(benchmark::State& state) {
  run_warp(state, mien::bench::face_warp_input(static_cast<int>(state.range(0))), 1);
}
void BM_warp_face_threads(benchmark::State& state) {
  run_warp(state, mien::bench::face_warp_input(static_cast<int>(state.range(0))), 0);
}
void BM_warp_moving(benchmark::State& state) {
  run_warp(state, mien::bench::moving_warp_input(static_cast<int>(state.range(0))), 1);
}
void BM_warp_moving_threads(benchmark::State& state) {
  run_warp(state, mien::bench::moving_warp_input(static_cast<int>(state.range(0))), 0);
}

}  // namespace

BENCHMARK(BM_warp_face)->Arg(512)->Arg(1024)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_warp_face_threads)->Arg(512)->Arg(1024)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_warp_moving)->Arg(512)->Arg(1024)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_warp_moving_threads)->Arg(512)->Arg(1024)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();

// The smooth warp (WarpMode::smooth): the dense mesh's CPU warp, single-threaded, on
// the same face and smile; what a slider change costs from the model to pixels in both
// modes (synthesize_face: model, FCPs, field or mesh, fold-over check; then the warp);
// and the once-per-face rig.
namespace {

void BM_warp_smooth(benchmark::State& state) {
  run_warp(state, mien::bench::smooth_warp_input(static_cast<int>(state.range(0))), 1);
}

/// range(0) = image side, range(1) = 0 triangles / 1 smooth. Frames alternate between
/// two slider settings, so every frame computes a new expression and a new warp.
/// What both slider benchmarks share: the photo, its rig in the asked mode, the bundled
/// additive model and the two slider settings the frames alternate between.
struct SliderFrames {
  explicit SliderFrames(const benchmark::State& state)
      : size(static_cast<int>(state.range(0))),
        mode(state.range(1) ? mien::WarpMode::smooth : mien::WarpMode::triangles),
        photo(mien::test::test_picture(size, size, 3)),
        rig(mien::build_face_rig(mien::test::neutral_face(size, size), size, size, {mode, true})),
        model(mien::load_model(mien::asset_path("models/additive.json"))) {}
  mien::SynthesizedFace next() { return mien::synthesize_face(rig, *model, settings[frame++ % 2]); }
  const char* label() const { return mode == mien::WarpMode::smooth ? "smooth" : "triangles"; }

  int size;
  mien::WarpMode mode;
  mien::Image photo;
  mien::FaceRig rig;
  std::unique_ptr<mien::ExpressionModel> model;
  mien::EmotionVector settings[2] = {{0, 0, 0, 0.3, 1.0, 0}, {0.8, 0, 0, 0, 0.6, 0}};
  int frame = 0;
};

void BM_slider_frame(benchmark::State& state) {
  SliderFrames frames(state);
  const mien::FaceRig& rig = frames.rig;
  mien::Image dst = frames.photo;
  for (auto _ : state) {
    const mien::SynthesizedFace face = frames.next();
    mien::warp_triangles(frames.photo, rig.mesh.vertices, face.moved, rig.mesh.triangles, dst, {1});
    benchmark::DoNotOptimize(dst.pixels.data());
    benchmark::ClobberMemory();
  }
  state.counters["triangles"] = static_cast<double>(rig.mesh.triangles.size());
  state.SetLabel(frames.label());
}

/// The same, plus what the app also draws per frame: overlay_layer (the expression
/// texture's folds and the mouth interior) composited over the warp, i.e. render_face.
/// The synthetic face has no real skin, but the layers' cost depends on the moved
/// points' extent, not on the pixels.
void BM_slider_frame_with_layers(benchmark::State& state) {
  SliderFrames frames(state);
  for (auto _ : state) {
    const mien::Image out = mien::render_face(frames.photo, frames.rig, frames.next(), {1});
    benchmark::DoNotOptimize(out.pixels.data());
    benchmark::ClobberMemory();
  }
  state.SetLabel(frames.label());
}

/// The expression alone (model + FCPs + field + fold-overs), no warp.
void BM_smooth_deform(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  const mien::FaceRig rig =
      mien::build_face_rig(mien::test::neutral_face(size, size), size, size, {mien::WarpMode::smooth, true});
  const auto model = mien::load_model(mien::asset_path("models/additive.json"));
  int frame = 0;
  for (auto _ : state) {
    const mien::SynthesizedFace face =
        mien::synthesize_face(rig, *model, {0, 0, 0, 0.3, 0.5 + 0.5 * (frame++ % 2), 0});
    benchmark::DoNotOptimize(face.moved.data());
  }
  state.counters["vertices"] = static_cast<double>(rig.mesh.vertices.size());
}

/// Once per face: centres, TPS system, dense mesh, per-vertex rows.
void BM_smooth_rig(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  const mien::Shape neutral = mien::test::neutral_face(size, size);
  for (auto _ : state) {
    const mien::FaceRig rig = mien::build_face_rig(neutral, size, size, {mien::WarpMode::smooth, true});
    benchmark::DoNotOptimize(rig.mesh.vertices.data());
  }
}

}  // namespace

BENCHMARK(BM_warp_smooth)->Arg(512)->Arg(1024)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_slider_frame)->ArgsProduct({{1024}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_slider_frame_with_layers)->ArgsProduct({{1024}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_smooth_deform)->Arg(1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_smooth_rig)->Arg(1024)->Unit(benchmark::kMillisecond);
