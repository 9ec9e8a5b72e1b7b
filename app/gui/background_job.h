#pragma once
// One long task at a time off the UI thread: opening a large photo, Auto-place (one face
// or a queue), training, exports. The worker reports progress (0..1, or indeterminate)
// and a message, checks for Cancel, and returns what to do with its result; that is run
// on the UI thread by poll() (App calls it once per frame), so the app's state is only
// ever touched there and a result lands as one step (the apply records the undo step).
// A worker may also post() intermediate results (a downscaled photo while the full one
// decodes, each face of a batch as it is placed); they run on the UI thread in order.
// No ImGui, GL or App here: tests/app drives it headless.

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace mien::gui {

/// What the UI thread runs with a worker's result.
using JobApply = std::function<void()>;

/// The worker's side: report, check for Cancel, post intermediate results.
class JobControl {
 public:
  /// `fraction` in 0..1; a negative fraction means "no idea how far" (indeterminate).
  void progress(double fraction, const std::string& message = {});
  bool cancelled() const { return cancel_.load(); }
  /// Queues `apply` for the UI thread (run by the next poll(), before the final result).
  void post(JobApply apply);

 private:
  friend class BackgroundJob;
  std::atomic<bool> cancel_{false};
  mutable std::mutex mutex_;
  double fraction_ = -1.0;
  std::string message_;
  std::vector<JobApply> posted_;
};

struct JobStatus {
  std::string name;          ///< e.g. "Auto-place 5 faces"; empty when no job runs
  double fraction = -1.0;    ///< 0..1, or < 0 when indeterminate
  std::string message;
  double seconds = 0.0;      ///< since the job started
  bool cancelling = false;
};

/// How a job ended (what poll() returns once per job).
struct JobOutcome {
  enum class Kind { done, cancelled, failed };
  std::string name;
  Kind kind = Kind::done;
  std::string error;         ///< the exception's message when failed
  double seconds = 0.0;      ///< wall time, start to the result applied
};

/// Gives the calling thread the lowest CPU priority (workers: the UI thread goes first).
void lower_this_thread_priority();

class BackgroundJob {
 public:
  /// The work: runs on a worker thread, returns the apply for the UI thread (may be empty).
  /// An exception fails the job with its message; after Cancel the returned apply is dropped
  /// and an exception is the cancel taking effect (the job ends as cancelled).
  using Work = std::function<JobApply(JobControl&)>;

  BackgroundJob() = default;
  ~BackgroundJob();  ///< cancels a running job and waits for its worker
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;

  /// Starts `work` as `name`. False (nothing started) while another job runs: one at a
  /// time keeps the results' order obvious and two jobs never fight over the face.
  bool start(std::string name, Work work);
  bool running() const { return active_; }
  /// Asks the worker to stop; poll() reports the job as cancelled once it has.
  void cancel();
  /// UI thread, once a frame: runs posted results; when the worker has finished, runs its
  /// apply (unless cancelled) and returns the outcome. Nothing while it still works.
  std::optional<JobOutcome> poll();
  /// Waits (blocking) for the running job and applies it: for headless tests and scripts.
  std::optional<JobOutcome> wait();
  JobStatus status() const;
  /// The CPU seconds all job workers have used so far (the running one included): the
  /// frame log subtracts it from the process's CPU time to get what the window cost.
  double workers_cpu_seconds() const;

 private:
  using Clock = std::chrono::steady_clock;
  void run_posted();

  std::string name_;
  bool active_ = false;
  Clock::time_point started_{};
  std::unique_ptr<JobControl> control_;
  std::thread worker_;
  std::atomic<bool> finished_{false};
  std::atomic<double> worker_cpu_at_end_{0.0};  ///< the running worker's CPU seconds, set as it ends
  double ended_workers_cpu_ = 0.0;                 ///< of the workers joined so far
  JobApply result_;
  std::string error_;
};

}  // namespace mien::gui
