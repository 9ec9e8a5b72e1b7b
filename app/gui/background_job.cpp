#include "gui/background_job.h"

#include <algorithm>
#include <ctime>
#include <exception>

#include <pthread.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace mien::gui {

void lower_this_thread_priority() {
  // The window's thread must win the CPU over the work it waits for (on a busy machine
  // a worker at the same priority delays frames by 100 ms and more). Linux: nice is
  // per thread. Failing to lower it is harmless.
  (void)setpriority(PRIO_PROCESS, static_cast<id_t>(::syscall(SYS_gettid)), 19);
}

void JobControl::progress(double fraction, const std::string& message) {
  std::lock_guard lock(mutex_);
  fraction_ = fraction < 0 ? -1.0 : std::min(1.0, fraction);
  if (!message.empty()) message_ = message;
}

void JobControl::post(JobApply apply) {
  std::lock_guard lock(mutex_);
  posted_.push_back(std::move(apply));
}

BackgroundJob::~BackgroundJob() {
  if (control_) control_->cancel_ = true;
  if (worker_.joinable()) worker_.join();
}

bool BackgroundJob::start(std::string name, Work work) {
  if (active_) return false;
  if (worker_.joinable()) worker_.join();
  name_ = std::move(name);
  active_ = true;
  started_ = Clock::now();
  control_ = std::make_unique<JobControl>();
  finished_ = false;
  result_ = {};
  error_.clear();
  worker_cpu_at_end_ = 0.0;
  worker_ = std::thread([this, work = std::move(work), control = control_.get()] {
    lower_this_thread_priority();
    try {
      result_ = work(*control);
    } catch (const std::exception& e) {
      error_ = e.what();
      if (error_.empty()) error_ = "failed";
    } catch (...) {
      error_ = "failed (unknown error)";
    }
    timespec cpu{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu);
    worker_cpu_at_end_ = static_cast<double>(cpu.tv_sec) + static_cast<double>(cpu.tv_nsec) * 1e-9;
    finished_ = true;  // publishes result_, error_ and the CPU time (sequentially consistent store)
  });
  return true;
}

void BackgroundJob::cancel() {
  if (active_ && control_) control_->cancel_ = true;
}

void BackgroundJob::run_posted() {
  std::vector<JobApply> posted;
  {
    std::lock_guard lock(control_->mutex_);
    posted.swap(control_->posted_);
  }
  // After Cancel the intermediate results are dropped too: nothing lands once the user said stop.
  if (control_->cancelled()) return;
  for (JobApply& a : posted)
    if (a) a();
}

std::optional<JobOutcome> BackgroundJob::poll() {
  if (!active_) return std::nullopt;
  run_posted();
  if (!finished_) return std::nullopt;
  worker_.join();
  ended_workers_cpu_ += worker_cpu_at_end_;
  run_posted();  // what was posted between the last poll and the end
  JobOutcome out;
  out.name = name_;
  // The job is over before its apply runs, so the apply may start the next job (a
  // queue's face that arrives and is auto-placed).
  JobApply apply = std::move(result_);
  result_ = {};
  active_ = false;
  if (control_->cancelled()) {
    out.kind = JobOutcome::Kind::cancelled;  // also when the worker stopped by throwing (a decode cut short)
  } else if (!error_.empty()) {
    out.kind = JobOutcome::Kind::failed;
    out.error = error_;
  } else {
    try {
      if (apply) apply();
    } catch (const std::exception& e) {
      out.kind = JobOutcome::Kind::failed;
      out.error = e.what();
    }
  }
  out.seconds = std::chrono::duration<double>(Clock::now() - started_).count();
  return out;
}

std::optional<JobOutcome> BackgroundJob::wait() {
  while (active_) {
    if (auto out = poll()) return out;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return std::nullopt;
}

double BackgroundJob::workers_cpu_seconds() const {
  double current = 0.0;
  if (worker_.joinable()) {
    if (finished_) {
      current = worker_cpu_at_end_;
    } else {
      clockid_t clock{};
      timespec cpu{};
      // Fails only in the instant the worker ends (before finished_): counted next frame.
      if (pthread_getcpuclockid(const_cast<std::thread&>(worker_).native_handle(), &clock) == 0 &&
          clock_gettime(clock, &cpu) == 0)
        current = static_cast<double>(cpu.tv_sec) + static_cast<double>(cpu.tv_nsec) * 1e-9;
    }
  }
  return ended_workers_cpu_ + current;
}

JobStatus BackgroundJob::status() const {
  JobStatus s;
  if (!active_) return s;
  s.name = name_;
  s.seconds = std::chrono::duration<double>(Clock::now() - started_).count();
  s.cancelling = control_->cancelled();
  std::lock_guard lock(control_->mutex_);
  s.fraction = control_->fraction_;
  s.message = control_->message_;
  return s;
}

}  // namespace mien::gui
