#pragma once
// --frame-log FILE: one line per frame, "index interval_ms job fraction cpu_ms photo",
// so a test can check that the window kept drawing while a background job ran (the
// --stats summary only covers frames that redrew the warp). `job` is 1 while a job
// runs; fraction is its progress (-1 indeterminate). cpu_ms is the CPU time the process
// used since the frame before, less the job's worker thread: what drawing the window
// cost (the UI thread, the GL driver's threads), which the machine's load does not
// inflate the way it inflates the interval. photo: 0 none open, 1 the preview of a
// photo still loading, 2 the photo itself. Written in batches, and on close.

#include <fstream>
#include <string>

namespace mien::gui {

class FrameLog {
 public:
  explicit FrameLog(const std::string& path);
  ~FrameLog();
  struct Frame {
    int index = 0;
    double interval_ms = 0.0;
    bool job_running = false;
    double fraction = -1.0;
    double cpu_ms = 0.0;
    int photo = 0;
  };
  void add(const Frame& f, double now);
  bool enabled() const { return !path_.empty(); }

 private:
  void flush();
  std::string path_;
  std::string pending_;
  double last_flush_ = 0.0;
};

}  // namespace mien::gui
