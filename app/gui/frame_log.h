#pragma once
// --frame-log FILE: one line per frame, "index interval_ms job fraction", so a test can
// check that the window kept drawing while a background job ran (the --stats summary
// only covers frames that redrew the warp). `job` is 1 while a job runs; fraction is
// its progress (-1 indeterminate). Written in batches, and on close.

#include <fstream>
#include <string>

namespace mien::gui {

class FrameLog {
 public:
  explicit FrameLog(const std::string& path);
  ~FrameLog();
  void add(int frame, double interval_ms, bool job_running, double fraction, double now);
  bool enabled() const { return !path_.empty(); }

 private:
  void flush();
  std::string path_;
  std::string pending_;
  double last_flush_ = 0.0;
};

}  // namespace mien::gui
