#include "gui/journal_writer.h"

#include <chrono>
#include <pthread.h>
#include <utility>

namespace mien::gui {
namespace fs = std::filesystem;

JournalWriter::~JournalWriter() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  thread_.join();  // run() empties the queue before it returns
}

void JournalWriter::post(Task task) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    tasks_.push_back(std::move(task));
    if (!thread_.joinable()) {
      thread_ = std::thread([this] { run(); });
      pthread_setname_np(thread_.native_handle(), "mien-journal");
    }
  }
  wake_.notify_one();
}

void JournalWriter::run() {
  std::optional<EditJournal> journal;  // this thread's alone
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stop_ || !tasks_.empty(); });
    if (tasks_.empty()) return;  // stopping, and everything is done
    Task task = std::move(tasks_.front());
    tasks_.pop_front();
    working_ = true;
    lock.unlock();
    const auto start = std::chrono::steady_clock::now();
    std::string error;
    try {
      task(journal);
    } catch (const std::exception& e) {
      error = e.what();
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    lock.lock();
    working_ = false;
    busy_ms_ += ms;
    if (!error.empty()) errors_.push_back("edit journal failed: " + error);
    if (tasks_.empty()) idle_.notify_all();
  }
}

void JournalWriter::record(const fs::path& file, const Shape& base, const Shape& points) {
  path_ = file;
  post([this, file, base, points](std::optional<EditJournal>& j) {
    if (!j || j->path() != file) {
      j.reset();
      j = EditJournal::create(file, base);
    }
    if (j->record(points)) {
      std::lock_guard<std::mutex> lock(mutex_);
      ++records_;
    }
  });
}

void JournalWriter::compact(const Shape& base) {
  if (path_.empty()) return;
  post([file = path_, base](std::optional<EditJournal>& j) {
    if (!j || j->path() != file) return;  // it never started (a failed create): nothing to compact
    try {
      j->compact(base);
    } catch (...) {
      j.reset();
      std::error_code ec;
      fs::remove(file, ec);
      throw;
    }
  });
}

void JournalWriter::resume(const fs::path& file, JournalReplay replay) {
  path_ = file;
  post([file, replay = std::move(replay)](std::optional<EditJournal>& j) {
    j.reset();
    j = EditJournal::resume(file, replay);
  });
}

void JournalWriter::close() {
  if (path_.empty()) return;
  path_.clear();
  post([](std::optional<EditJournal>& j) { j.reset(); });
}

void JournalWriter::remove(const fs::path& file) {
  if (path_ == file) path_.clear();
  post([file](std::optional<EditJournal>& j) {
    if (j && j->path() == file) j.reset();
    std::error_code ec;
    fs::remove(file, ec);  // gone already is as good
  });
}

void JournalWriter::drain() {
  std::unique_lock<std::mutex> lock(mutex_);
  idle_.wait(lock, [this] { return tasks_.empty() && !working_; });
}

std::vector<std::string> JournalWriter::take_errors() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(errors_, {});
}

void JournalWriter::take_work(double& busy_ms, int& records) {
  std::lock_guard<std::mutex> lock(mutex_);
  busy_ms = std::exchange(busy_ms_, 0.0);
  records = std::exchange(records_, 0);
}

}  // namespace mien::gui
