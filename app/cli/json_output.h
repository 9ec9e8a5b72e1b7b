#pragma once
// --json: machine-readable results on stdout for scripts (R, Python) that drive mien.
// With --json a command prints exactly one JSON document on stdout and nothing else
// there; warnings and progress stay on stderr.

#include <nlohmann/json.hpp>

#include "cli/auto_place.h"
#include "mien/types.h"

namespace mien::cli {

class ArgParser;

using Json = nlohmann::ordered_json;

/// Registers --json on a command.
void add_json_flag(ArgParser& parser);

/// {"happy": 0.8, "sad": 0, ...}: all six, in the paper's order.
Json emotion_json(const EmotionVector& emotion);

/// [[x, y], ...] in pixels.
Json points_json(const Shape& points);

/// {"source": "dlib", "face_index": 0, "faces_found": 1, "box": [l, t, r, b], "confidence": c}
Json placement_json(const AutoPlacement& placement);

/// Prints the document (indented) and a newline on stdout.
void print_json(const Json& document);

}  // namespace mien::cli
