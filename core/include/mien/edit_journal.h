#pragma once
// The app's edit journal: every completed edit of a face's points is appended to a small file and
// fsync'd before record() returns (the app calls it on a thread of its own: app/gui/journal_writer.h),
// so a crash or kill -9 loses no recorded edit; the next open replays it and offers it (issue 12 item 4).
// No GL, no GUI: the app decides when an edit is complete, this file keeps it.
//
// Format (text, one record a line, append-only):
//
//   mien-journal 1
//   <n> <crc> base <count> <x0> <y0> <x1> <y1> ...      the points when the journal began
//   <n> <crc> edit <count> <i>:<x>,<y> <j>:<x>,<y> ...  after an edit: the point count
//                                                       and every point that changed
//
// <n> is the payload's length in bytes and <crc> its CRC-32 (8 hex digits); numbers
// are written in the shortest form that reads back bit for bit. A record that is cut
// short (the app killed in the middle of a write), or whose length or checksum does not
// match, ends the replay: it and anything after it are ignored, and the journal resumes
// after the last good record. Compaction rewrites the file atomically as one base
// record (on save, and after kCompactAfterEdits edits so it stays small).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "mien/types.h"

namespace mien {

/// What a journal holds, replayed.
struct JournalReplay {
  Shape base;                    ///< the points when the journal (or its last compaction) began
  Shape points;                  ///< base with every good edit applied
  std::size_t edits = 0;         ///< good edit records since the base
  bool torn_tail = false;        ///< a cut-short or damaged record was found (and ignored)
  std::uintmax_t good_bytes = 0; ///< length of the file up to the end of the last good record
};

/// Replays the journal at `path`. nullopt when there is no such file. FileError naming
/// the file when it is not a journal (another file, or a header that is not
/// "mien-journal 1"); a damaged record is not an error (see torn_tail).
std::optional<JournalReplay> replay_journal(const std::filesystem::path& path);

class EditJournal {
 public:
  /// Compacted after this many edit records (one base record again).
  static constexpr std::size_t kCompactAfterEdits = 2000;

  /// Starts a journal whose base is `base`, replacing any file at `path` (atomically).
  /// FileError naming the file when it cannot be written.
  static EditJournal create(const std::filesystem::path& path, const Shape& base);
  /// Continues the journal that `replay` came from: cuts off a torn tail, then appends
  /// after the last good record; the current state is replay.points.
  static EditJournal resume(const std::filesystem::path& path, const JournalReplay& replay);

  EditJournal(EditJournal&& other) noexcept;
  EditJournal& operator=(EditJournal&& other) noexcept;
  EditJournal(const EditJournal&) = delete;
  EditJournal& operator=(const EditJournal&) = delete;
  ~EditJournal();

  /// Appends the difference between `points` and the last recorded state, and
  /// fdatasync's it before returning; nothing when they are equal. Returns true when a
  /// record was written. FileError naming the file when the write fails (the state is
  /// then unchanged, and the next record repeats the difference).
  bool record(const Shape& points);
  /// Rewrites the journal atomically as a single base record `base` (after a save:
  /// the saved points). FileError naming the file on failure.
  void compact(const Shape& base);

  const std::filesystem::path& path() const { return path_; }
  const Shape& state() const { return state_; }
  std::size_t edits() const { return edits_; }

 private:
  EditJournal(std::filesystem::path path, int fd, Shape state, std::size_t edits);
  void close_fd();

  std::filesystem::path path_;
  int fd_ = -1;
  Shape state_;
  std::size_t edits_ = 0;
};

/// The journal beside an annotation: "<dir>/<stem>.journal" (face.fcp.json ->
/// face.fcp.journal).
std::filesystem::path journal_path_for(const std::filesystem::path& annotation);

}  // namespace mien
