// The mouth-interior layer (mouth_interior.h): it is computed on the CPU every frame in
// the app (a slider change), so it must stay a small part of the 16 ms frame budget.
// Input: the synthetic face scaled to N x N with its jaw opened by a quarter of the
// mouth width (a wide-open mouth: the largest layer the face gives), on the test picture.

#include <benchmark/benchmark.h>

#include "mien/mouth_interior.h"
#include "mien/synthesis.h"
#include "../tests/core/synthetic_face.h"

namespace {

void BM_mouth_interior_layer(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  const mien::Image photo = mien::test::test_picture(size, size, 3);
  const mien::Shape neutral = mien::test::neutral_face(size, size);
  const mien::FaceRig rig = mien::build_face_rig(neutral, size, size);
  const mien::SynthesizedFace face = mien::deform_face(rig, mien::test::open_jaw(neutral, 0.25));
  std::size_t pixels = 0;
  for (auto _ : state) {
    mien::ImageLayer layer = mien::mouth_interior_layer(photo, rig, face);
    pixels = layer.rgba.pixels.size() / 4;
    benchmark::DoNotOptimize(layer.rgba.pixels.data());
  }
  state.counters["layer_px"] = static_cast<double>(pixels);
}

}  // namespace

BENCHMARK(BM_mouth_interior_layer)->Arg(512)->Arg(1024)->Arg(2048)->Unit(benchmark::kMicrosecond);
