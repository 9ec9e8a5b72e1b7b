#include "gui/frame_log.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace mien::gui {

FrameLog::FrameLog(const std::string& path) : path_(path) {
  if (!path_.empty()) std::ofstream(path_, std::ios::trunc) << "# frame interval_ms job fraction cpu_ms photo events_ms jobs_ms upload_ms ui_ms render_ms swap_ms ui_cpu_ms ui_queued_ms gl_queued_ms time_s journal_ms journal_disk_ms journal_records\n";
}

FrameLog::~FrameLog() { flush(); }

void FrameLog::add(const Frame& f, double now) {
  if (path_.empty()) return;
  char line[320];
  std::snprintf(line, sizeof line, "%d %.2f %d %.3f %.2f %d %.2f %.2f %.2f %.2f %.2f %.2f %.2f %.2f %.2f %.4f %.2f %.2f %d\n", f.index, f.interval_ms,
                f.job_running ? 1 : 0, f.fraction, f.cpu_ms, f.photo, f.events_ms, f.jobs_ms, f.upload_ms, f.ui_ms,
                f.render_ms, f.swap_ms, f.ui_cpu_ms, f.ui_queued_ms, f.gl_queued_ms, f.time_s,
                f.journal_ms, f.journal_disk_ms, f.journal_records);
  pending_ += line;
  if (now - last_flush_ > 0.5) {  // a few writes a second, never one per frame
    last_flush_ = now;
    flush();
  }
}

void FrameLog::thread_schedstat(double& run_s, double& delay_s) {
  // "run_ns delay_ns timeslices" (Documentation/scheduler/sched-stats.rst).
  std::ifstream in("/proc/thread-self/schedstat");
  unsigned long long run = 0, delay = 0;
  if (!(in >> run >> delay)) run = delay = 0;
  run_s = static_cast<double>(run) * 1e-9;
  delay_s = static_cast<double>(delay) * 1e-9;
}

double FrameLog::gl_threads_queued_ms() {
  double most = 0.0;
  std::error_code ec;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", ec)) {
    std::string name;
    std::getline(std::ifstream(task.path() / "comm"), name);
    if (name.rfind("llvmpipe", 0) != 0) continue;
    std::ifstream in(task.path() / "schedstat");
    unsigned long long run = 0, delay = 0;
    if (!(in >> run >> delay)) continue;
    const double d = static_cast<double>(delay) * 1e-9;
    auto [it, fresh] = gl_delay_s_.try_emplace(task.path().filename().string(), d);
    if (!fresh) most = std::max(most, (d - it->second) * 1000.0);
    it->second = d;
  }
  return most;
}

void FrameLog::flush() {
  if (path_.empty() || pending_.empty()) return;
  std::ofstream(path_, std::ios::app) << pending_;
  pending_.clear();
}

}  // namespace mien::gui
