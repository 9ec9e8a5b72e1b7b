#pragma once
// What `mien batch` makes: one row per output image (a face, its optional annotation,
// an emotion vector, where to write). Rows come from a manifest file or from the cross
// product of a folder of faces and a list of emotion vectors. Parsing only: running the
// rows is the CLI's job (app/cli/batch_runner.h).
//
// CSV manifest: a header row naming the columns, in any order:
//   face,annotation,emotion,output          (emotion: "happy=1,sad=0.5", quoted when it has commas)
//   face,happy,sad,angry,fear,surprised,disgusted,output   (one number per slider; missing = 0)
// `annotation` is optional (column absent or cell empty: the FCPs are placed
// automatically). Fields may be double-quoted ("" is a quote inside). '#' starts a
// comment line. Relative paths are relative to the manifest's folder.
//
// JSON manifest: an array of rows, or {"rows": [...]}; a row is
//   {"face": "a.jpg", "annotation": "a.pts", "emotion": "happy=1" | {"happy": 1} | [6 numbers],
//    "output": "out/a_happy.png"}

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mien/types.h"

namespace mien {

struct BatchRow {
  std::filesystem::path face;
  std::optional<std::filesystem::path> annotation;  ///< none: place the FCPs automatically
  EmotionVector emotion{};
  std::filesystem::path output;
  std::string where;  ///< "manifest.csv line 4", "faces/a.jpg x happy=1": names the row in messages
};

/// Reads a .csv or .json manifest (by extension). FileError naming the file and the
/// line or row for anything malformed: unknown or missing columns, a bad emotion, an
/// empty face or output, two rows writing the same output.
std::vector<BatchRow> read_batch_manifest(const std::filesystem::path& manifest);

/// A ';'-separated list of emotion vectors ("happy=1;sad=1;happy=0.5,fear=0.5"), each
/// in parse_emotion's syntax. UsageError naming the entry.
std::vector<EmotionVector> parse_emotion_list(const std::string& text);

/// A file-name-safe label for an emotion vector: "happy1", "happy0.5_fear0.5", "neutral".
std::string emotion_label(const EmotionVector& emotion);

/// The photos (.png, .jpg, .jpeg, any case) directly in `folder`, sorted by name,
/// leaving out the PNGs mien wrote (output_mark.h).
/// FileError when the folder cannot be read or holds none.
std::vector<std::filesystem::path> list_face_photos(const std::filesystem::path& folder);

/// The annotation beside a photo, when one exists: <stem>.fcp.json, <stem>.json,
/// <stem>.pts or <stem>.tem in the same folder (first found).
std::optional<std::filesystem::path> annotation_beside(const std::filesystem::path& photo);

/// Every face x every emotion, face-major: output = out_dir / "<face stem>_<emotion_label>.png".
std::vector<BatchRow> cross_product_rows(const std::vector<std::filesystem::path>& faces,
                                         const std::vector<EmotionVector>& emotions,
                                         const std::filesystem::path& out_dir);

}  // namespace mien
