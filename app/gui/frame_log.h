#pragma once
// --frame-log FILE: one line per frame, "index interval_ms job fraction cpu_ms photo",
// so a test can check that the window kept drawing while a background job ran (the
// --stats summary only covers frames that redrew the warp). `job` is 1 while a job
// runs; fraction is its progress (-1 indeterminate). cpu_ms is the CPU time the process
// used since the frame before, less the job's worker thread: what drawing the window
// cost (the UI thread, the GL driver's threads), which the machine's load does not
// inflate the way it inflates the interval. photo: 0 none open, 1 the preview of a
// photo still loading, 2 the photo itself. Then where the interval went, wall ms:
// events (glfwPollEvents, and the backends' NewFrame, which asks the X server for the
// cursor and the window's size), jobs (poll_jobs: a job's posted results and its apply, on
// the UI thread), upload (LiveWarp::ensure_source and Teach's photo upload), ui (building
// the frame, the upload included), render (ImGui's draw data to GL) and swap
// (glfwSwapBuffers: llvmpipe rasterizes here). render and swap are those of the frame
// before: they run after this line is made, and they are part of this line's interval.
// ui_cpu: the UI thread's own CPU over the same span; ui_queued: the time it was ready to
// run but waited for a core (the kernel's schedstat run delay: the machine's load, not
// the app's doing); gl_queued: the same for the GL driver's threads (llvmpipe-N, which
// rasterize what the UI thread waits for at the swap), the most any one of them waited;
// time_s: CLOCK_MONOTONIC at the line (to line it up with a profiler's
// samples). Then the edit journal (journal_writer.h): journal_ms, the UI thread's wall
// time in autosave_if_due (handing edits to the writer, and any drain() in the frame);
// journal_disk_ms, the writer thread's time on the calls it finished since the frame
// before (its appends and fdatasyncs); journal_records, the records it appended. The UI
// thread no longer waits for the disk when journal_ms stays small while journal_disk_ms
// is not. Written in batches, and on close.

#include <chrono>
#include <fstream>
#include <map>
#include <string>

namespace mien::gui {

/// Adds the wall time of its scope to `sink` (ms): the frame log's phase columns.
class PhaseTimer {
 public:
  explicit PhaseTimer(double& sink) : sink_(sink), start_(std::chrono::steady_clock::now()) {}
  ~PhaseTimer() { stop(); }
  /// Adds the time so far (once); the destructor then adds nothing.
  void stop() {
    if (stopped_) return;
    stopped_ = true;
    sink_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  double& sink_;
  std::chrono::steady_clock::time_point start_;
  bool stopped_ = false;
};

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
    double events_ms = 0, jobs_ms = 0, upload_ms = 0, ui_ms = 0, render_ms = 0, swap_ms = 0, ui_cpu_ms = 0;
    double ui_queued_ms = 0, gl_queued_ms = 0, time_s = 0;
    double journal_ms = 0, journal_disk_ms = 0;
    int journal_records = 0;
  };
  /// The calling thread's schedstat (run time and run delay, seconds); zeros when the
  /// kernel does not report it.
  static void thread_schedstat(double& run_s, double& delay_s);
  /// Since the last call: the longest run delay of one of this process's llvmpipe threads (ms).
  double gl_threads_queued_ms();
  void add(const Frame& f, double now);
  bool enabled() const { return !path_.empty(); }

 private:
  void flush();
  std::string path_;
  std::string pending_;
  double last_flush_ = 0.0;
  std::map<std::string, double> gl_delay_s_;  ///< /proc/self/task/TID -> its last run delay
};

}  // namespace mien::gui
