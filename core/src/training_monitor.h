#pragma once
// Inside training: turns "stage X is 40 % done" into the caller's TrainingProgress
// (training_progress.h), keeps the fraction monotone, limits the call rate and throws
// TrainingCancelled when the callback says stop. Used on the calling thread only.

#include <algorithm>
#include <chrono>
#include <string>

#include "mien/training_progress.h"

namespace mien::detail {

class TrainingMonitor {
 public:
  explicit TrainingMonitor(const TrainingCallback& callback)
      : callback_(callback), start_(std::chrono::steady_clock::now()) {}

  /// The next stage covers [begin, end] of the whole (fractions of the total work).
  void stage(std::string name, double begin, double end, std::size_t samples = 0) {
    name_ = std::move(name);
    begin_ = begin;
    end_ = end;
    if (samples > 0) samples_ = samples;
    report(0.0, true);
  }
  /// `local` (0..1) of the current stage is done. Calls the callback when the whole
  /// moved by at least 0.5 % since the last call (or `force`).
  void report(double local, bool force = false) {
    if (!callback_) return;
    const double f = std::max(last_, begin_ + (end_ - begin_) * std::clamp(local, 0.0, 1.0));
    if (!force && f - last_ < 0.005) return;
    last_ = f;
    TrainingProgress p;
    p.stage = name_;
    p.fraction = f;
    p.samples = samples_;
    p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (!callback_(p)) throw TrainingCancelled();
  }
  void done() {
    stage("done", 1.0, 1.0);
  }
  /// A monitor for a sub-task (e.g. one training inside a sigma search) that maps its
  /// whole [0, 1] into the current stage's range: the sub-task's own stage names are
  /// replaced by this stage's name.
  TrainingCallback nested() {
    return [this](const TrainingProgress& p) {
      report(p.fraction);
      return true;  // report() throws when the outer callback cancels
    };
  }
  bool active() const { return static_cast<bool>(callback_); }

 private:
  const TrainingCallback& callback_;
  std::chrono::steady_clock::time_point start_;
  std::string name_;
  double begin_ = 0.0, end_ = 0.0, last_ = 0.0;
  std::size_t samples_ = 0;
};

}  // namespace mien::detail
