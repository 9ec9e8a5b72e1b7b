#pragma once
// The open face's edit journal (mien/edit_journal.h), written by a thread of its own.
// The UI thread used to append and fdatasync every completed edit itself before the
// frame went on: 5-30 ms of waiting for the disk per edit on this machine, and the
// likely cause of 350-470 ms stalls at load 14 (issue 13). It now hands each call to
// the writer and goes on. The writer does the calls one at a time, in the order they
// were made, each as EditJournal does it (an append and an fdatasync per record; create
// and compaction rewrite the file atomically), so a kill -9 loses only what was handed
// over in the last moment before it (the record being written, or still queued), and a
// record cut short is ignored by the replay as before.
//
// Reading a journal back (opening a face, a restore) must first drain() the writer:
// what was asked for is then on disk. Failures come back as messages (take_errors).

#include <condition_variable>
#include <deque>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "mien/edit_journal.h"

namespace mien::gui {

class JournalWriter {
 public:
  JournalWriter() = default;
  ~JournalWriter();  ///< finishes what was asked for, then stops the thread
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;

  /// The journal that is open, or will be once the writer gets to it (empty: none), as
  /// the calls so far leave it. The UI thread's view: every call below sets it at once.
  const std::filesystem::path& path() const { return path_; }
  bool is_open() const { return !path_.empty(); }

  /// Appends `points` to the journal `journal`; when that is not the open one, first
  /// starts it from `base` (replacing a file there). A failure to start it leaves none
  /// open, and the next record tries again (as EditJournal::create and record do).
  void record(const std::filesystem::path& journal, const Shape& base, const Shape& points);
  /// Compacts the open journal to `base` (after a save). Should that fail, the journal
  /// is removed: the saved annotation holds every edit.
  void compact(const Shape& base);
  /// Goes on with the journal `replay` came from (restoring it): cuts off its torn tail
  /// and appends after its last good record.
  void resume(const std::filesystem::path& journal, JournalReplay replay);
  /// Closes the open journal; its file stays (another face is opened).
  void close();
  /// Deletes `file` (a journal or an older app's autosave), closing it first if it is
  /// the open journal.
  void remove(const std::filesystem::path& file);

  /// Waits until everything asked for so far is done. Any thread.
  void drain();
  /// What failed since the last call, one message each ("edit journal failed: ...").
  std::vector<std::string> take_errors();
  /// Since the last call: the time the writer spent on calls (ms, its wall clock: the
  /// disk's writes and flushes) and how many records it appended. For the frame log.
  void take_work(double& busy_ms, int& records);

 private:
  using Task = std::function<void(std::optional<EditJournal>&)>;
  void post(Task task);
  void run();

  std::filesystem::path path_;  ///< UI thread only

  std::mutex mutex_;
  std::condition_variable wake_;  ///< a task was posted, or stop
  std::condition_variable idle_;  ///< the queue has emptied
  std::deque<Task> tasks_;
  bool working_ = false;          ///< a task taken from the queue is running
  bool stop_ = false;
  std::vector<std::string> errors_;
  double busy_ms_ = 0.0;
  int records_ = 0;
  std::thread thread_;            ///< started by the first call
};

}  // namespace mien::gui
