#pragma once
// The face queue: the photos an annotator works through (a folder, several files, or a
// training set's photos), where each one's annotation lives, and how far each is.
// No ImGui, GL or App: the rules (what "done" means, where next/previous go, what is
// counted) are tested headless (tests/app/test_queue.cpp); App moves through it
// (app_queue.cpp) and the strip draws it (queue_panel.cpp).
//
// States, as the strip colours them:
//   empty       no point placed
//   partly      1..29 points
//   auto-placed 30 points from Auto-place that nobody has looked at yet
//   done        30 points, and the face was shown to the annotator (or opened complete)
//   reviewed    done, and marked reviewed (queue.review)
// "17 of 100 done" counts done + reviewed.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mien/schema.h"
#include "mien/training_set.h"
#include "mien/types.h"

namespace mien::gui {

enum class FaceState { empty, partly, auto_placed, done, reviewed };
const char* face_state_name(FaceState s);

struct QueueItem {
  std::filesystem::path photo;        ///< absolute
  std::filesystem::path annotation;   ///< where its annotation is written (absolute)
  FaceState state = FaceState::empty;
  std::size_t points = 0;             ///< how many are placed
};

/// The state a face with `points` placed has when first seen from disk.
FaceState state_for_points(std::size_t points, std::size_t schema_size);

class FaceQueue {
 public:
  /// Photos in a folder (.png/.jpg/.jpeg, not recursive), sorted by name, leaving out
  /// the PNGs mien wrote (output_mark.h: exported frames, animations, sheets).
  /// FileError when the folder cannot be read or holds no photo.
  static FaceQueue from_folder(const std::filesystem::path& folder, const Schema& schema);
  /// These photos, in this order (duplicates dropped).
  static FaceQueue from_photos(const std::vector<std::filesystem::path>& photos, const Schema& schema);
  /// Every photo of a training set: each subject's neutral, then its expressive photos.
  /// `set_file` resolves relative paths. FileError when it names no photo.
  static FaceQueue from_training_set(const TrainingSet& set, const std::filesystem::path& set_file,
                                     const Schema& schema);

  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  const std::vector<QueueItem>& items() const { return items_; }
  QueueItem& item(std::size_t i) { return items_.at(i); }
  const QueueItem& item(std::size_t i) const { return items_.at(i); }
  /// How many of the folder's images from_folder left out as mien's own outputs.
  std::size_t left_out_outputs() const { return left_out_outputs_; }
  /// The face shown, or -1 before the first is opened.
  int current() const { return current_; }
  void set_current(int i) { current_ = i; }
  /// The index after / before the current one, or nullopt at the ends.
  std::optional<std::size_t> next() const;
  std::optional<std::size_t> previous() const;
  /// The first face that is not done or reviewed after the current one (wrapping), if any.
  std::optional<std::size_t> next_unfinished() const;

  /// After the annotator edited face `i`, which now has `points` of `schema_size`: a
  /// complete face is done (a reviewed one stays reviewed), fewer is partly placed.
  void update_points(std::size_t i, std::size_t points, std::size_t schema_size);
  /// After Auto-place wrote 30 points for face `i` that nobody has looked at yet.
  void mark_auto_placed(std::size_t i, std::size_t points);
  /// The annotator moved on from face `i` having seen it: an auto-placed face is done.
  void mark_seen(std::size_t i);
  /// Toggles reviewed on a complete face (false when it is not complete).
  bool toggle_reviewed(std::size_t i);

  std::size_t count(FaceState s) const;
  /// done + reviewed.
  std::size_t finished() const;
  /// "17 of 100 done".
  std::string counter_text() const;
  /// The index of the face with this photo (absolute or not), if it is in the queue.
  std::optional<std::size_t> find(const std::filesystem::path& photo) const;

 private:
  void add(const std::filesystem::path& photo, const std::filesystem::path& annotation, const Schema& schema);
  std::vector<QueueItem> items_;
  int current_ = -1;
  std::size_t left_out_outputs_ = 0;
};

/// True for .png/.jpg/.jpeg (any case).
bool is_photo_file(const std::filesystem::path& p);

}  // namespace mien::gui
