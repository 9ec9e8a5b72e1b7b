#pragma once
// Progress and cancel for training (train_model, model.h). A long training (10,000
// samples take tens of seconds) tells its caller how far it is and lets it stop:
//
//   TrainOptions options;
//   options.progress = [&](const TrainingProgress& p) {
//     bar.set(p.fraction, p.stage);    // the CLI's bar, the app's background job
//     return !cancel_requested;        // false = stop: train_model throws TrainingCancelled
//   };
//
// Promises:
//  - The callback is called only on the thread that called train_model (never on a
//    worker thread), so it needs no lock of its own beyond what its caller shares.
//  - It is called at least once at the start (fraction 0) and once at the end
//    (fraction 1, stage "done") of a training that succeeds, and between those often
//    enough for a bar (every block of the kernel matrix and of the factorization, every
//    sigma of an automatic search), but at most a few hundred times.
//  - fraction never decreases. It is an estimate of the work done (the factorization's
//    flops dominate for large sets), not of the time.
//  - Returning false cancels: train_model stops at its next check (within one block),
//    frees its memory and throws TrainingCancelled; nothing is written or returned.

#include <cstddef>
#include <functional>
#include <string>

#include "mien/error.h"

namespace mien {

struct TrainingProgress {
  /// What is running, for a human: "kernel matrix", "factorization", "solve",
  /// "training error", "sigma search 3/25", "done". Not for code to compare against.
  std::string stage;
  double fraction = 0.0;      ///< 0..1 of the whole training, never decreasing
  std::size_t samples = 0;    ///< the size of the system being solved (centres)
  double seconds = 0.0;       ///< wall time since train_model started
};

/// Return false to cancel. See the header comment for when and where it is called.
using TrainingCallback = std::function<bool(const TrainingProgress&)>;

/// Thrown by train_model when the callback returned false. An Error (the CLI exits 1
/// with the message, the app shows it), but callers that offer Cancel may catch it
/// first and say nothing.
class TrainingCancelled : public Error {
 public:
  TrainingCancelled() : Error("training cancelled") {}
};

}  // namespace mien
