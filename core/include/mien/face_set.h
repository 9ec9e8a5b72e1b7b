#pragma once
// Face sets in the London layout (data/london, data/lisa):
//   <dir>/fcp30.csv            subject,expression,source,x0,y0,...,x29,y29 (pixels)
//   <dir>/images/<subject>_<expression>.jpg
// Several sources ("dlib", "human", "faceplusplus") may annotate the same image.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mien/schema.h"
#include "mien/types.h"

namespace mien {

struct FaceRecord {
  std::string subject;     ///< e.g. "001" or "lisa1"
  std::string expression;  ///< e.g. "neutral", "smile"
  std::string source;      ///< e.g. "dlib", "human"
  Shape points;            ///< pixels, schema order, always schema.size() points
};

/// A neutral and an expressive record of one subject from one source.
struct FacePair {
  const FaceRecord* neutral = nullptr;
  const FaceRecord* expressive = nullptr;
};

class FaceSet {
 public:
  /// Reads <dir>/fcp30.csv. FileError "<csv>: line N: <problem>" for a wrong header,
  /// a wrong column count, a bad or non-finite number, or a duplicate
  /// (subject, expression, source).
  static FaceSet load(const std::filesystem::path& dir, const Schema& schema = Schema::fcp30());

  const std::filesystem::path& dir() const { return dir_; }
  const std::vector<FaceRecord>& records() const { return records_; }

  /// The record, or nullptr.
  const FaceRecord* find(const std::string& subject, const std::string& expression,
                         const std::string& source) const;
  /// All records of one source, in file order.
  std::vector<const FaceRecord*> by_source(const std::string& source) const;
  /// Subjects in order of first appearance.
  std::vector<std::string> subjects() const;

  /// For every subject with both a `neutral_expression` and an `expression` record of
  /// `source`, the pair (in subject order). E.g. pairs("dlib") for London's smiles.
  std::vector<FacePair> pairs(const std::string& source, const std::string& expression = "smile",
                              const std::string& neutral_expression = "neutral") const;

  /// <dir>/images/<subject>_<expression>.jpg; when that file does not exist but
  /// <dir>/images/<subject>.jpg does (the lisa set: one image per subject), that one.
  /// The returned path is not otherwise checked for existence.
  std::filesystem::path image_path(const FaceRecord& r) const;
  std::filesystem::path image_path(const std::string& subject, const std::string& expression) const;

 private:
  std::filesystem::path dir_;
  std::vector<FaceRecord> records_;
};

}  // namespace mien
