// Throughput of `mien batch` (faces per second) on real London faces at their own
// 675x675 and enlarged to 1024x1024: the batch runner on all cores, each row
// synthesize_face + render_face (+ the atomic PNG write, which dominates). Wall time
// (UseRealTime): the work is spread over worker threads.
//   build/bench/mien_bench_batch --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <unistd.h>

#include "cli/batch_runner.h"
#include "mien/annotation.h"
#include "mien/defaults.h"
#include "mien/face_set.h"
#include "mien/image.h"
#include "mien/model.h"
#include "mien/paths.h"

namespace fs = std::filesystem;
using namespace mien;

namespace {

constexpr int kFaces = 6;

/// Bilinear enlargement (pixel centres at +0.5), for the 1024x1024 case.
Image resize(const Image& in, int side) {
  Image out(side, side, in.channels);
  const double s = static_cast<double>(in.width) / side;
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      const double sx = std::clamp((x + 0.5) * s - 0.5, 0.0, in.width - 1.0);
      const double sy = std::clamp((y + 0.5) * s - 0.5, 0.0, in.height - 1.0);
      const int x0 = static_cast<int>(sx), y0 = static_cast<int>(sy);
      const int x1 = std::min(x0 + 1, in.width - 1), y1 = std::min(y0 + 1, in.height - 1);
      const double fx = sx - x0, fy = sy - y0;
      for (int c = 0; c < in.channels; ++c) {
        const double v = (1 - fy) * ((1 - fx) * in.at(x0, y0, c) + fx * in.at(x1, y0, c)) +
                         fy * ((1 - fx) * in.at(x0, y1, c) + fx * in.at(x1, y1, c));
        out.at(x, y, c) = static_cast<unsigned char>(v + 0.5);
      }
    }
  return out;
}

/// kFaces London faces at `side` pixels, as PNG + .pts files in a temporary folder,
/// and their rows x the six emotions at full strength.
struct BatchFixture {
  fs::path dir;
  std::vector<BatchRow> rows;
  explicit BatchFixture(int side) {
    dir = fs::temp_directory_path() / ("mien-bench-batch-" + std::to_string(side) + "-" + std::to_string(::getpid()));
    fs::create_directories(dir / "out");
    const FaceSet set = FaceSet::load(data_dir() / "london");
    int n = 0;
    for (const FaceRecord* r : set.by_source("dlib")) {
      if (r->expression != "neutral" || n == kFaces) continue;
      Image photo = load_image(set.image_path(*r), 3);
      Shape points = r->points;
      if (photo.width != side) {
        const double k = static_cast<double>(side) / photo.width;
        photo = resize(photo, side);
        for (auto& p : points) p *= k;
      }
      const fs::path face = dir / (r->subject + ".png"), ann = dir / (r->subject + ".pts");
      save_png(face, photo);
      write_point_file(ann, points);
      for (std::size_t e = 0; e < kEmotionCount; ++e) {
        BatchRow row;
        row.face = face;
        row.annotation = ann;
        row.emotion[e] = 1.0;
        row.output = dir / "out" / (r->subject + "_" + std::string(kEmotionNames[e]) + ".png");
        row.where = row.output.filename().string();
        rows.push_back(row);
      }
      ++n;
    }
  }
  ~BatchFixture() { fs::remove_all(dir); }
};

BatchFixture& fixture(int side) {
  static std::map<int, std::unique_ptr<BatchFixture>> fixtures;
  auto& f = fixtures[side];
  if (!f) f = std::make_unique<BatchFixture>(side);
  return *f;
}

void BM_Batch(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  const bool write = state.range(1) != 0;
  const auto& f = fixture(side);
  static const auto model = load_model(asset_path(kDefaultModel));
  cli::BatchOptions options;
  options.write_outputs = write;
  options.threads = static_cast<int>(state.range(2));
  std::size_t written = 0;
  for (auto _ : state) {
    const auto report = cli::run_batch(f.rows, *model, options);
    if (report.failed) {
      state.SkipWithError(report.rows.front().error.c_str());
      break;
    }
    written += report.written;
  }
  state.SetItemsProcessed(static_cast<int64_t>(written));  // items/s = faces per second
  state.counters["threads"] = cli::batch_threads(options.threads);
  state.SetLabel(std::to_string(side) + "x" + std::to_string(side) + (write ? ", PNG written" : ", rendered only"));
}

}  // namespace

// Args: side, write PNGs (1) or render only (0), threads (0 = one per core).
BENCHMARK(BM_Batch)
    ->Args({675, 1, 0})
    ->Args({1024, 1, 0})
    ->Args({675, 0, 0})
    ->Args({1024, 0, 0})
    ->Args({675, 1, 1})
    ->Args({1024, 1, 1})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
