#pragma once
// Progress of a long command (batch, animate) on stderr: a bar redrawn in place when
// stderr is a terminal, plain lines otherwise (logs, pipes, CI), or nothing.
//
//   bar:    [##########..........]  57/120  47%  9.8 faces/s  ETA 6 s
//   lines:  mien batch: [57/120] wrote out/a_happy1.png
// Failures are always printed as their own line, above the bar.

#include <chrono>
#include <cstdio>
#include <string>

namespace mien::cli {

enum class ProgressMode { bar, lines, none };

/// "auto" (bar when stderr is a terminal, lines otherwise) | "bar" | "lines" | "none";
/// UsageError otherwise.
ProgressMode parse_progress_mode(const std::string& name);

class Progress {
 public:
  Progress(ProgressMode mode, std::string command, std::size_t total, std::string unit = "faces");
  /// One item done: `what` names it (the output written), `error` is empty on success.
  void step(std::size_t done, const std::string& what, const std::string& error = {});
  /// Ends the bar's line (call once, after the last step).
  void finish();

 private:
  void draw_bar(std::size_t done, bool force);
  ProgressMode mode_;
  std::string command_, unit_;
  std::size_t total_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool drawn_ = false;
};

}  // namespace mien::cli
