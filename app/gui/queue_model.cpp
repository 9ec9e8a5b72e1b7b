#include "gui/queue_model.h"

#include <algorithm>
#include <cctype>

#include "gui/documents.h"
#include "gui/state_folder.h"
#include "mien/annotation.h"
#include "mien/error.h"
#include "mien/output_mark.h"

namespace mien::gui {
namespace fs = std::filesystem;

const char* face_state_name(FaceState s) {
  switch (s) {
    case FaceState::empty: return "empty";
    case FaceState::partly: return "partly placed";
    case FaceState::auto_placed: return "auto-placed";
    case FaceState::done: return "done";
    case FaceState::reviewed: return "reviewed";
  }
  return "?";
}

bool is_photo_file(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e == ".png" || e == ".jpg" || e == ".jpeg";
}

FaceState state_for_points(std::size_t points, std::size_t schema_size) {
  if (points == 0) return FaceState::empty;
  return points >= schema_size ? FaceState::done : FaceState::partly;
}

void FaceQueue::add(const fs::path& photo_in, const fs::path& annotation_in, const Schema& schema) {
  std::error_code ec;
  const fs::path photo = fs::absolute(photo_in, ec).lexically_normal();
  if (find(photo)) return;
  QueueItem item;
  item.photo = photo;
  // As the single-face open does (documents.cpp): in a read-only folder the annotation
  // goes to the state folder, and a copy found there is the newer work.
  const fs::path beside = annotation_in.empty() ? annotation_path_for(photo) : fs::absolute(annotation_in, ec);
  item.annotation = is_bundled(beside) ? beside : writable_place_for(beside);
  const fs::path read_from = fs::exists(item.annotation, ec) ? item.annotation : beside;
  if (fs::exists(read_from, ec)) {
    try {
      item.points = std::min(read_annotation(read_from, schema).points.size(), schema.size());
    } catch (const std::exception&) {
      item.points = 0;  // a broken annotation shows as empty; opening the face names the problem
    }
  }
  item.state = state_for_points(item.points, schema.size());
  items_.push_back(std::move(item));
}

FaceQueue FaceQueue::from_folder(const fs::path& folder, const Schema& schema) {
  std::vector<fs::path> photos;
  std::size_t outputs = 0;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    if (!it->is_regular_file(ec) || !is_photo_file(it->path())) continue;
    if (is_mien_output(it->path())) ++outputs;
    else photos.push_back(it->path());
  }
  if (ec) throw FileError(folder.string(), "cannot read the folder: " + ec.message());
  if (photos.empty())
    throw FileError(folder.string(), "holds no photo (.png, .jpg, .jpeg) to annotate" +
                                         (outputs ? " (only " + std::to_string(outputs) + " images mien made)" : std::string()));
  std::sort(photos.begin(), photos.end());
  FaceQueue q = from_photos(photos, schema);
  q.left_out_outputs_ = outputs;
  return q;
}

FaceQueue FaceQueue::from_photos(const std::vector<fs::path>& photos, const Schema& schema) {
  FaceQueue q;
  for (const fs::path& p : photos) q.add(p, {}, schema);
  return q;
}

FaceQueue FaceQueue::from_training_set(const TrainingSet& set, const fs::path& set_file, const Schema& schema) {
  FaceQueue q;
  std::error_code ec;
  const fs::path base = fs::absolute(set_file, ec).parent_path();
  auto add_entry = [&](const fs::path& annotation_rel, const Annotation& a) {
    const fs::path annotation = annotation_rel.empty() ? fs::path()
                                : annotation_rel.is_absolute() ? annotation_rel : base / annotation_rel;
    if (a.image.empty()) return;
    const fs::path photo = a.image.is_absolute() ? a.image : (annotation.empty() ? base : annotation.parent_path()) / a.image;
    q.add(photo, annotation, schema);
  };
  for (const Subject& s : set.subjects) {
    add_entry(s.neutral_path, s.neutral);
    for (const ExpressiveEntry& e : s.expressive) add_entry(e.annotation_path, e.annotation);
  }
  if (q.empty()) throw FileError(set_file.string(), "names no photo to annotate");
  return q;
}

std::optional<std::size_t> FaceQueue::next() const {
  const std::size_t n = current_ < 0 ? 0 : static_cast<std::size_t>(current_) + 1;
  if (n >= items_.size()) return std::nullopt;
  return n;
}

std::optional<std::size_t> FaceQueue::previous() const {
  if (current_ <= 0) return std::nullopt;
  return static_cast<std::size_t>(current_ - 1);
}

std::optional<std::size_t> FaceQueue::next_unfinished() const {
  const std::size_t n = items_.size();
  const std::size_t start = current_ < 0 ? 0 : static_cast<std::size_t>(current_) + 1;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = (start + k) % n;
    if (items_[i].state != FaceState::done && items_[i].state != FaceState::reviewed) return i;
  }
  return std::nullopt;
}

void FaceQueue::update_points(std::size_t i, std::size_t points, std::size_t schema_size) {
  QueueItem& it = items_.at(i);
  it.points = points;
  // Completing a face, or editing a complete one, is the annotator's own work: done
  // (a reviewed face stays reviewed).
  if (points == 0) it.state = FaceState::empty;
  else if (points < schema_size) it.state = FaceState::partly;
  else if (it.state != FaceState::reviewed) it.state = FaceState::done;
}

void FaceQueue::mark_auto_placed(std::size_t i, std::size_t points) {
  QueueItem& it = items_.at(i);
  it.points = points;
  it.state = FaceState::auto_placed;
}

void FaceQueue::mark_seen(std::size_t i) {
  QueueItem& it = items_.at(i);
  if (it.state == FaceState::auto_placed) it.state = FaceState::done;
}

bool FaceQueue::toggle_reviewed(std::size_t i) {
  QueueItem& it = items_.at(i);
  if (it.state == FaceState::reviewed) {
    it.state = FaceState::done;
    return true;
  }
  if (it.state != FaceState::done && it.state != FaceState::auto_placed) return false;
  it.state = FaceState::reviewed;
  return true;
}

std::size_t FaceQueue::count(FaceState s) const {
  return static_cast<std::size_t>(std::count_if(items_.begin(), items_.end(), [s](const QueueItem& it) { return it.state == s; }));
}

std::size_t FaceQueue::finished() const { return count(FaceState::done) + count(FaceState::reviewed); }

std::string FaceQueue::counter_text() const {
  return std::to_string(finished()) + " of " + std::to_string(items_.size()) + " done";
}

std::optional<std::size_t> FaceQueue::find(const fs::path& photo) const {
  std::error_code ec;
  const fs::path p = fs::absolute(photo, ec).lexically_normal();
  for (std::size_t i = 0; i < items_.size(); ++i)
    if (items_[i].photo == p) return i;
  return std::nullopt;
}

}  // namespace mien::gui
