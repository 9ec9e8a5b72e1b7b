#include "cli/progress.h"

#include <unistd.h>

#include <algorithm>

#include "mien/error.h"

namespace mien::cli {

ProgressMode parse_progress_mode(const std::string& name) {
  if (name == "auto") return isatty(fileno(stderr)) ? ProgressMode::bar : ProgressMode::lines;
  if (name == "bar") return ProgressMode::bar;
  if (name == "lines") return ProgressMode::lines;
  if (name == "none") return ProgressMode::none;
  throw UsageError("--progress: expected auto, bar, lines or none, got '" + name + "'");
}

Progress::Progress(ProgressMode mode, std::string command, std::size_t total, std::string unit)
    : mode_(mode), command_(std::move(command)), unit_(std::move(unit)), total_(total),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {
  if (mode_ == ProgressMode::bar) draw_bar(0, true);
}

void Progress::draw_bar(std::size_t done, bool force) {
  const auto now = std::chrono::steady_clock::now();
  // Redraw at most 10 times a second: a terminal is slow next to a fast batch.
  if (!force && now - last_draw_ < std::chrono::milliseconds(100) && done < total_) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
  constexpr int kWidth = 30;
  const double fraction = total_ ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  const int filled = static_cast<int>(fraction * kWidth);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(kWidth - filled), '.');
  char eta[32] = "";
  if (done > 0 && done < total_ && rate > 0)
    std::snprintf(eta, sizeof eta, "  ETA %.0f s", static_cast<double>(total_ - done) / rate);
  std::fprintf(stderr, "\r\033[K[%s] %zu/%zu %3.0f%%  %.1f %s/s%s", bar.c_str(), done, total_, 100.0 * fraction, rate,
               unit_.c_str(), eta);
  std::fflush(stderr);
  drawn_ = true;
}

void Progress::step(std::size_t done, const std::string& what, const std::string& error) {
  switch (mode_) {
    case ProgressMode::none:
      if (!error.empty()) std::fprintf(stderr, "mien %s: error: %s\n", command_.c_str(), error.c_str());
      break;
    case ProgressMode::lines:
      if (error.empty())
        std::fprintf(stderr, "mien %s: [%zu/%zu] wrote %s\n", command_.c_str(), done, total_, what.c_str());
      else
        std::fprintf(stderr, "mien %s: [%zu/%zu] error: %s: %s\n", command_.c_str(), done, total_, what.c_str(),
                     error.c_str());
      break;
    case ProgressMode::bar:
      if (!error.empty()) {
        // The failure on a line of its own, then the bar again below it.
        std::fprintf(stderr, "\r\033[Kmien %s: error: %s: %s\n", command_.c_str(), what.c_str(), error.c_str());
        draw_bar(done, true);
      } else {
        draw_bar(done, false);
      }
      break;
  }
  std::fflush(stderr);
}

void Progress::finish() {
  if (mode_ == ProgressMode::bar && drawn_) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

}  // namespace mien::cli
