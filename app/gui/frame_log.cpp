#include "gui/frame_log.h"

#include <cstdio>

namespace mien::gui {

FrameLog::FrameLog(const std::string& path) : path_(path) {
  if (!path_.empty()) std::ofstream(path_, std::ios::trunc) << "# frame interval_ms job fraction cpu_ms photo\n";
}

FrameLog::~FrameLog() { flush(); }

void FrameLog::add(const Frame& f, double now) {
  if (path_.empty()) return;
  char line[128];
  std::snprintf(line, sizeof line, "%d %.2f %d %.3f %.2f %d\n", f.index, f.interval_ms, f.job_running ? 1 : 0, f.fraction,
                f.cpu_ms, f.photo);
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
