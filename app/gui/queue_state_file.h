#pragma once
// The queue states that a face's points cannot tell, kept across restarts: "auto-placed"
// (30 points from Auto-place nobody has looked at yet) and "reviewed". Every other state
// follows from the annotation's point count (queue_model.h).
//
// They are kept beside the photos, in one small file per photo folder,
// "<folder>/mien-queue.json" (in the state folder when the folder is read-only, as the
// annotations are: state_folder.h), written atomically:
//   {"format": "mien-queue-state", "version": 1,
//    "faces": [{"photo": "001_neutral.jpg", "state": "reviewed", "annotation": "<hash>"}]}
// "annotation" is a hash of the annotation file's bytes when the state was recorded: a
// state recorded for other points (the annotation edited by another program, or the
// points never saved) is not applied, and the face falls back to what its points say.
// Faces of other folders' files, and faces in states the points tell, are left as they
// are, so several queues over one folder share its file.

#include <cstdint>
#include <filesystem>
#include <map>

#include "gui/queue_model.h"

namespace mien::gui {

/// "<folder>/mien-queue.json", or its place in the state folder for a read-only folder.
std::filesystem::path queue_state_path(const std::filesystem::path& photo_folder);

/// FNV-1a over the file's bytes; 0 when it cannot be read.
std::uint64_t annotation_hash(const std::filesystem::path& annotation);

class QueueStateFile {
 public:
  /// Applies the recorded auto-placed / reviewed states to the faces whose annotation
  /// is the one they were recorded for. A missing or unreadable file changes nothing
  /// (the states then follow the points); returns how many faces were restored.
  std::size_t restore(FaceQueue& queue);
  /// Writes each photo folder's file when what it should hold changed since the last
  /// save (or restore). Returns an error message for a folder that cannot be written
  /// (the states are then not kept), else empty.
  std::string save(const FaceQueue& queue);

 private:
  std::uint64_t hash_of(const std::filesystem::path& annotation);
  struct Cached {
    std::filesystem::file_time_type time;
    std::uintmax_t size = 0;
    std::uint64_t hash = 0;
  };
  std::map<std::filesystem::path, Cached> hashes_;        ///< by annotation, valid while time and size are
  std::map<std::filesystem::path, std::string> written_;  ///< each state file's last contents
};

}  // namespace mien::gui
