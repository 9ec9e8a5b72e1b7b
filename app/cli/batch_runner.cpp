#include "cli/batch_runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "cli/auto_place.h"
#include "cli/common.h"
#include "mien/annotation.h"
#include "mien/error.h"
#include "mien/image.h"
#include "mien/model.h"

namespace fs = std::filesystem;

namespace mien::cli {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// One face as its rows share it: loaded and rigged by the first row that needs it
/// (the others wait on `once`), released after its last row.
struct FaceEntry {
  std::once_flag once;
  std::mutex release;
  std::size_t rows_left = 0;
  // Set by `once`:
  Image photo;
  FaceRig rig;
  bool auto_placed = false;
  std::string error;  ///< why the face cannot be used: every row of it fails with this
};

void prepare_face(FaceEntry& face, const BatchRow& row, const BatchOptions& options) {
  try {
    face.photo = load_image(row.face);
    Shape points;
    if (row.annotation) {
      points = read_fcp30(*row.annotation);
      check_points_fit(points, face.photo, row.annotation->string());
    } else {
      points = place_fcps(face.photo, row.face.string(), options.face_index).fcp30;
      check_points_fit(points, face.photo, row.face.string());
      face.auto_placed = true;
    }
    face.rig = build_face_rig(points, face.photo.width, face.photo.height, options.synthesis);
  } catch (const std::exception& e) {
    face.error = e.what();
    face.photo = Image();
  }
}

BatchRowResult run_row(FaceEntry& face, const BatchRow& row, const ExpressionModel& model, const BatchOptions& options) {
  BatchRowResult r;
  r.done = true;
  std::call_once(face.once, [&] { prepare_face(face, row, options); });
  const auto start = Clock::now();
  r.auto_placed = face.auto_placed;
  if (!face.error.empty()) {
    r.error = face.error;
    return r;
  }
  try {
    const SynthesizedFace synthesized = synthesize_face(face.rig, model, row.emotion);
    const Image out = render_face(face.photo, face.rig, synthesized);
    if (options.write_outputs) {
      if (const fs::path parent = row.output.parent_path(); !parent.empty()) {
        std::error_code ec;
        fs::create_directories(parent, ec);
        if (ec) throw FileError(parent.string(), "cannot create the output folder: " + ec.message());
      }
      save_png(row.output, out);  // atomic: a temporary beside it, renamed over
    }
    r.ok = true;
    r.width = out.width;
    r.height = out.height;
    r.largest_move_px = synthesized.largest_move_px;
    r.foldovers = synthesized.foldovers.size();
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  r.seconds = seconds_since(start);
  return r;
}

}  // namespace

int batch_threads(int threads) {
  if (threads > 0) return threads;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

BatchReport run_batch(const std::vector<BatchRow>& rows, const ExpressionModel& model, const BatchOptions& options,
                      const BatchProgressFn& progress) {
  BatchReport report;
  report.rows.resize(rows.size());
  report.threads = std::min<int>(batch_threads(options.threads), std::max<int>(1, static_cast<int>(rows.size())));

  // One entry per distinct (photo, annotation); rows keep pointers into the map.
  std::map<std::pair<fs::path, fs::path>, std::unique_ptr<FaceEntry>> faces;
  std::vector<FaceEntry*> face_of(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    auto& entry = faces[{rows[i].face.lexically_normal(), rows[i].annotation.value_or(fs::path()).lexically_normal()}];
    if (!entry) entry = std::make_unique<FaceEntry>();
    ++entry->rows_left;
    face_of[i] = entry.get();
  }
  report.faces = faces.size();

  const auto start = Clock::now();
  std::atomic<std::size_t> next{0};
  std::mutex report_lock;
  std::size_t done = 0;
  const auto worker = [&] {
    while (true) {
      const std::size_t i = next.fetch_add(1);
      if (i >= rows.size()) break;
      FaceEntry& face = *face_of[i];
      BatchRowResult r = run_row(face, rows[i], model, options);
      {
        std::lock_guard lock(face.release);
        if (--face.rows_left == 0) face.photo = Image(), face.rig = FaceRig();  // its last row: free the pixels
      }
      std::lock_guard lock(report_lock);
      report.rows[i] = std::move(r);
      ++done;
      if (report.rows[i].ok) ++report.written;
      else ++report.failed;
      if (progress) progress(i, report.rows[i], done);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < report.threads; ++t) pool.emplace_back(worker);
  worker();  // the calling thread works too
  for (auto& t : pool) t.join();
  report.seconds = seconds_since(start);
  return report;
}

}  // namespace mien::cli
