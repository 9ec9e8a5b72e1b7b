#pragma once
// Runs the rows of `mien batch` on all cores: a pool of worker threads takes rows in
// order; each face (photo + annotation) is loaded and rigged once (build_face_rig) and
// released when its last row is done, so memory stays bounded by the faces in flight;
// each row is synthesize_face + render_face + save_png (atomic). A bad row (a corrupt
// photo, an annotation that does not fit, an unwritable output) fails alone, with its
// message; the others go on.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mien/batch_manifest.h"
#include "mien/synthesis.h"

namespace mien {
class ExpressionModel;
}

namespace mien::cli {

struct BatchOptions {
  int threads = 0;                   ///< 0: one per core
  SynthesisOptions synthesis;        ///< warp mode, mouth interior
  std::optional<int> face_index;     ///< for faces placed automatically (see auto_place.h)
  bool write_outputs = true;         ///< false: render only (benchmarks of the pipeline without PNG encoding)
};

struct BatchRowResult {
  bool done = false;                 ///< the row was attempted
  bool ok = false;
  std::string error;                 ///< when !ok: the message, naming the file and the problem
  bool auto_placed = false;          ///< its face's FCPs came from dlib
  int width = 0, height = 0;
  double largest_move_px = 0;
  std::size_t foldovers = 0;
  double seconds = 0;                ///< this row's own work (excludes waiting for its face)
};

struct BatchReport {
  std::vector<BatchRowResult> rows;  ///< one per input row, same order
  std::size_t written = 0, failed = 0;
  std::size_t faces = 0;             ///< distinct faces loaded
  int threads = 0;
  double seconds = 0;                ///< wall time of the whole batch
};

/// Called after each row, from the worker that ran it, one call at a time (under a
/// lock): `index` into the rows, its result, and how many rows are done so far.
using BatchProgressFn = std::function<void(std::size_t index, const BatchRowResult& result, std::size_t done)>;

/// Runs every row. Never throws for a bad row (its result says why); throws only for
/// what stops the whole batch (none of the rows can be started).
BatchReport run_batch(const std::vector<BatchRow>& rows, const ExpressionModel& model, const BatchOptions& options,
                      const BatchProgressFn& progress = {});

/// The number of worker threads `threads` asks for (0: hardware concurrency, at least 1).
int batch_threads(int threads);

}  // namespace mien::cli
