#include "cli/train_progress.h"

#include <cstdio>

namespace mien::cli {

TrainProgress::TrainProgress(ProgressMode mode, bool explicit_mode) : mode_(mode), explicit_(explicit_mode) {}

bool TrainProgress::operator()(const TrainingProgress& p) {
  if (mode_ == ProgressMode::none) return true;
  if (!explicit_ && p.seconds < 1.0 && !drawn_) return true;
  const auto now = std::chrono::steady_clock::now();
  if (mode_ == ProgressMode::bar) {
    if (drawn_ && p.fraction < 1.0 && now - last_draw_ < std::chrono::milliseconds(100)) return true;
    last_draw_ = now;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(p.fraction * kWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(kWidth - filled), '.');
    char eta[32] = "";
    // The fraction counts work, and the factorization's share grows with the set, so
    // the estimate is rough; it is shown only once there is something to go on.
    if (p.fraction > 0.05 && p.fraction < 1.0)
      std::snprintf(eta, sizeof eta, "  ETA %.0f s", p.seconds * (1.0 - p.fraction) / p.fraction);
    std::fprintf(stderr, "\r\033[K[%s] %3.0f%%  %s  %.1f s%s", bar.c_str(), 100.0 * p.fraction, p.stage.c_str(),
                 p.seconds, eta);
    drawn_ = true;
  } else {
    const int decile = static_cast<int>(p.fraction * 10.0);
    if (p.stage == last_stage_ && decile == last_decile_) return true;
    last_stage_ = p.stage;
    last_decile_ = decile;
    std::fprintf(stderr, "mien train: %3.0f%% %s (%.1f s, %zu samples)\n", 100.0 * p.fraction, p.stage.c_str(),
                 p.seconds, p.samples);
  }
  std::fflush(stderr);
  return true;
}

void TrainProgress::finish() {
  if (mode_ == ProgressMode::bar && drawn_) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

}  // namespace mien::cli
