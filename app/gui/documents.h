#pragma once
// Opening and saving the app's files, without any UI: what kind a file is, where a
// photo's annotation and autosave live, loading a face (photo + annotation).
// Every function throws mien::FileError naming the file; the app shows the message.

#include <filesystem>
#include <string>

#include "gui/app_state.h"

namespace mien::gui {

enum class FileKind { photo, annotation, point_file, training_set, model, unknown };

/// By extension; a .json is opened and its "format" field read. FileError for a
/// .json that is not JSON.
FileKind classify_file(const std::filesystem::path& path);

/// "<dir>/<stem>.fcp.json": where a photo's FCP30 annotation is kept.
std::filesystem::path annotation_path_for(const std::filesystem::path& photo);
/// "<dir>/<annotation stem>.autosave.json" (astronaut.fcp.json -> astronaut.fcp.autosave.json).
std::filesystem::path autosave_path_for(const std::filesystem::path& annotation);
/// True when `path` lies inside the bundled assets (saves there go through Save As).
bool is_bundled(const std::filesystem::path& path);

struct LoadedFace {
  FaceDocument doc;
  Shape points;                      ///< from the annotation (may be fewer than the schema's)
  /// Non-empty when unsaved work was found: the face's edit journal (edit_journal.h)
  /// whose replay differs from the annotation, or else an older app's newer
  /// <name>.autosave.json.
  std::filesystem::path autosave;
};

/// A photo, with its annotation when one exists beside it.
LoadedFace load_face_from_photo(const std::filesystem::path& photo, const Schema& schema);
/// load_face_from_photo without decoding the photo (its size from the header): the
/// annotation and unsaved work, points checked against width x height. doc.image empty.
LoadedFace load_photo_annotation(const std::filesystem::path& photo, const Schema& schema, int width, int height);
/// A mien annotation (.json) and the photo it names.
LoadedFace load_face_from_annotation(const std::filesystem::path& annotation, const Schema& schema);

/// Writes the annotation atomically; `image` is stored relative to the annotation's folder.
void save_face_annotation(const std::filesystem::path& annotation, const std::filesystem::path& image,
                          const Shape& points);

/// The points of any point file (.pts/.tem/.json with 30, 68 or 189 points) as FCP30.
Shape import_points(const std::filesystem::path& path, const Schema& schema);

}  // namespace mien::gui
