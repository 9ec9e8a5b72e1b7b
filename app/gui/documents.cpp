#include "gui/documents.h"

#include <algorithm>
#include <cctype>

#include <nlohmann/json.hpp>

#include "mien/edit_journal.h"
#include "mien/error.h"
#include "mien/json_reader.h"
#include "mien/paths.h"
#include "mien/point_checks.h"
#include "gui/state_folder.h"

namespace mien::gui {
namespace fs = std::filesystem;
namespace {

std::string lower_ext(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

fs::path absolute_normal(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  return (ec ? p : a).lexically_normal();
}

/// The unsaved work to offer for an annotation: its journal when replaying it gives other
/// points than the annotation holds, else a legacy autosave newer than the annotation.
/// A journal that cannot be read is not offered (the open goes on; the next edit
/// starts a new journal).
fs::path unsaved_work(const fs::path& annotation, const Shape& points);

bool newer_than(const fs::path& a, const fs::path& b) {
  std::error_code ec1, ec2;
  if (!fs::exists(a, ec1)) return false;
  if (!fs::exists(b, ec2)) return true;
  return fs::last_write_time(a, ec1) > fs::last_write_time(b, ec2);
}

void check_point_count(const Shape& points, const Schema& schema, const fs::path& path) {
  if (points.size() > schema.size())
    throw FileError(path.string(), "has " + std::to_string(points.size()) + " points, the schema has " +
                                       std::to_string(schema.size()));
}

}  // namespace

FileKind classify_file(const fs::path& path) {
  const std::string ext = lower_ext(path);
  if (ext == ".png" || ext == ".jpg" || ext == ".jpeg") return FileKind::photo;
  if (ext == ".pts" || ext == ".tem") return FileKind::point_file;
  if (ext != ".json") return FileKind::unknown;
  const nlohmann::json j = read_json_file(path, kLargeJsonLimits);
  const std::string format = j.is_object() && j.contains("format") && j["format"].is_string()
                                 ? j["format"].get<std::string>() : "";
  if (format == "mien-annotation") return FileKind::annotation;
  if (format == "mien-trainingset") return FileKind::training_set;
  if (format == "mien-model") return FileKind::model;
  throw FileError(path.string(), "unknown \"format\" " + quote_for_message(format) +
                                     " (expected mien-annotation, mien-trainingset or mien-model)");
}

namespace {

fs::path unsaved_work(const fs::path& annotation, const Shape& points) {
  try {
    const fs::path journal = journal_path_for(annotation);
    if (const auto replay = replay_journal(journal); replay && replay->points != points) return journal;
  } catch (const Error&) {
  }
  const fs::path autosave = autosave_path_for(annotation);
  return newer_than(autosave, annotation) ? autosave : fs::path();
}

}  // namespace

fs::path annotation_path_for(const fs::path& photo) {
  return photo.parent_path() / (photo.stem().string() + ".fcp.json");
}

fs::path autosave_path_for(const fs::path& annotation) {
  // Keeps the .json extension so the ordinary annotation reader and writer serve it.
  return annotation.parent_path() / (annotation.stem().string() + ".autosave.json");
}

bool is_bundled(const fs::path& path) {
  try {
    const fs::path assets = absolute_normal(asset_dir());
    const fs::path p = absolute_normal(path);
    auto [a, b] = std::mismatch(assets.begin(), assets.end(), p.begin(), p.end());
    return a == assets.end();
  } catch (const Error&) {
    return false;
  }
}

LoadedFace load_face_from_photo(const fs::path& photo_in, const Schema& schema) {
  Image image = load_image(absolute_normal(photo_in));
  LoadedFace out = load_photo_annotation(photo_in, schema, image.width, image.height);
  out.doc.image = std::move(image);
  return out;
}

LoadedFace load_photo_annotation(const fs::path& photo_in, const Schema& schema, int width, int height) {
  LoadedFace out;
  const fs::path photo = absolute_normal(photo_in);
  out.doc.image_path = photo;
  // In a read-only folder the annotation is kept in the state folder; one found there
  // is the newer work, one beside the photo is read when there is none.
  const fs::path beside = annotation_path_for(photo);
  out.doc.annotation_path = is_bundled(beside) ? beside : writable_place_for(beside);
  std::error_code ec;
  const fs::path read_from = fs::exists(out.doc.annotation_path, ec) ? out.doc.annotation_path : beside;
  if (fs::exists(read_from, ec)) {
    Annotation a = read_annotation(read_from, schema);
    check_point_count(a.points, schema, read_from);
    check_points_fit(a.points, width, height, read_from.string());
    out.points = a.points;
  }
  out.doc.saved_points = out.points;
  out.autosave = unsaved_work(out.doc.annotation_path, out.points);
  return out;
}

LoadedFace load_face_from_annotation(const fs::path& annotation_in, const Schema& schema) {
  const fs::path given = absolute_normal(annotation_in);
  // In a read-only folder saves go to the state folder (and a copy found there wins).
  const fs::path annotation = is_bundled(given) ? given : writable_place_for(given);
  std::error_code exists_ec;
  const fs::path read_from = fs::exists(annotation, exists_ec) ? annotation : given;
  Annotation a = read_annotation(read_from, schema);
  check_point_count(a.points, schema, read_from);
  if (a.image.empty()) throw FileError(read_from.string(), "names no \"image\" to annotate");
  const fs::path photo = a.image.is_absolute() ? a.image : read_from.parent_path() / a.image;
  LoadedFace out;
  out.doc.image_path = photo.lexically_normal();
  out.doc.image = load_image(out.doc.image_path);
  out.doc.annotation_path = annotation;
  check_points_fit(a.points, out.doc.image, annotation.string());
  out.points = a.points;
  out.doc.saved_points = a.points;
  out.autosave = unsaved_work(annotation, out.points);
  return out;
}

void save_face_annotation(const fs::path& annotation, const fs::path& image, const Shape& points) {
  Annotation a;
  a.points = points;
  const fs::path rel = image.lexically_relative(annotation.parent_path());
  a.image = rel.empty() ? image : rel;
  write_annotation(annotation, a);
}

Shape import_points(const fs::path& path, const Schema& schema) {
  if (lower_ext(path) == ".json") {
    Annotation a = read_annotation(path, schema);
    check_point_count(a.points, schema, path);
    return a.points;
  }
  return read_fcp30(path, schema);
}

}  // namespace mien::gui
