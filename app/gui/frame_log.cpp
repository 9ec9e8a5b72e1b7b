#include "gui/frame_log.h"

#include <cstdio>

namespace mien::gui {

FrameLog::FrameLog(const std::string& path) : path_(path) {
  if (!path_.empty()) std::ofstream(path_, std::ios::trunc) << "# frame interval_ms job fraction\n";
}

FrameLog::~FrameLog() { flush(); }

void FrameLog::add(int frame, double interval_ms, bool job_running, double fraction, double now) {
  if (path_.empty()) return;
  char line[96];
  std::snprintf(line, sizeof line, "%d %.2f %d %.3f\n", frame, interval_ms, job_running ? 1 : 0, fraction);
  pending_ += line;
  if (now - last_flush_ > 0.5) {  // a few writes a second, never one per frame
    last_flush_ = now;
    flush();
  }
}

void FrameLog::flush() {
  if (path_.empty() || pending_.empty()) return;
  std::ofstream(path_, std::ios::app) << pending_;
  pending_.clear();
}

}  // namespace mien::gui
