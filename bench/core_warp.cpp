// CPU warp speed: a 90-triangle FCP30 face mesh, neutral -> smile, RGB, at 512^2,
// 1024^2 and 2048^2; single-threaded and with every hardware thread. The "moving"
// variants move every vertex (anchors too), so no triangle can be copied unchanged.

#include <benchmark/benchmark.h>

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
