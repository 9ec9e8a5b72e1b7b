// Decoding a large photo (image.h, image_preview.h): the full JPEG decode the app runs
// off the UI thread, and the 1/8 preview it shows first. Input: the test picture at
// 8000 x 8000 (64 megapixels, the size gui_large_photo opens), encoded once by stb at
// quality 90; every figure is for decoding those bytes from memory.

#include <benchmark/benchmark.h>

#include <stb/stb_image_write.h>  // declarations only: libstb carries the code

#include "mien/image.h"
#include "mien/image_preview.h"
#include "../tests/core/synthetic_face.h"

namespace {

const std::string& large_jpeg() {
  static const std::string bytes = [] {
    const mien::Image picture = mien::test::test_picture(8000, 8000, 3);
    std::string out;
    stbi_write_jpg_to_func(
        [](void* ctx, void* data, int size) {
          static_cast<std::string*>(ctx)->append(static_cast<char*>(data), static_cast<std::size_t>(size));
        },
        &out, picture.width, picture.height, 3, picture.pixels.data(), 90);
    return out;
  }();
  return bytes;
}

void BM_decode_jpeg_full(benchmark::State& state) {
  const std::string& bytes = large_jpeg();
  for (auto _ : state) {
    mien::Image image = mien::decode_image(bytes, "large.jpg");
    benchmark::DoNotOptimize(image.pixels.data());
  }
  state.counters["MB_in"] = static_cast<double>(bytes.size()) / 1e6;
}

void BM_decode_jpeg_preview(benchmark::State& state) {
  const std::string& bytes = large_jpeg();
  const int denominator = static_cast<int>(state.range(0));
  for (auto _ : state) {
    mien::Image image = mien::decode_jpeg_scaled(bytes, "large.jpg", denominator);
    benchmark::DoNotOptimize(image.pixels.data());
  }
}

}  // namespace

BENCHMARK(BM_decode_jpeg_full)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_decode_jpeg_preview)->Arg(8)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
