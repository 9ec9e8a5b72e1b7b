#pragma once
// mien train's progress on stderr, fed by core's training callback (training_progress.h):
//
//   bar:    [#############.................]  43%  training  12.4 s  ETA 16 s
//   lines:  mien train: 40% training (12.4 s)
//
// A bar is redrawn in place at most 10 times a second; lines come at each stage and
// every 10 %. Chosen "auto", neither appears before the training has run for a second,
// so the everyday small sets (31 samples, milliseconds) print nothing extra; asked for
// explicitly (--progress bar|lines) they appear from the start.

#include <chrono>
#include <string>

#include "cli/progress.h"
#include "mien/training_progress.h"

namespace mien::cli {

class TrainProgress {
 public:
  TrainProgress(ProgressMode mode, bool explicit_mode);
  /// The callback for TrainOptions::progress; never cancels.
  bool operator()(const TrainingProgress& p);
  /// Ends the bar's line if one was drawn.
  void finish();

 private:
  ProgressMode mode_;
  bool explicit_;
  std::chrono::steady_clock::time_point last_draw_{};
  std::string last_stage_;
  int last_decile_ = -1;
  bool drawn_ = false;
};

}  // namespace mien::cli
