#pragma once
// The mien annotation JSON object, shared by annotation files and the inline
// annotations of training sets. Internal to mien_core.

#include <string>

#include <nlohmann/json.hpp>

#include "mien/annotation.h"

namespace mien::detail {

/// Points of an annotation object ({"format":"mien-annotation", "points":[[x,y],...]}).
/// `file` names the file for FileError; `where` (may be empty) the entry inside it,
/// e.g. "subjects[2].neutral". `require_header` asks for format and version (files
/// must have them; inline objects in a training set may leave them out).
struct AnnotationJson {
  Annotation annotation;
  std::string schema;  ///< as written, empty when absent
};
AnnotationJson annotation_from_json(const nlohmann::json& object, const std::string& file, const std::string& where,
                                    bool require_header);

/// The annotation object as written to files (format, version, schema, image, placed, points).
nlohmann::ordered_json annotation_to_json(const Shape& points, const std::string& schema,
                                          const std::filesystem::path& image);

/// Text of an annotation object, one point per line so files stay diffable.
std::string annotation_json_text(const nlohmann::ordered_json& object);

}  // namespace mien::detail
