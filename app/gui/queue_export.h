#pragma once
// Batch export of a queue's faces (no App, no UI: the app runs it as a background job,
// tests/app call it directly). Only complete faces (all the schema's points) are
// written; the others are counted as skipped. Every file is written atomically.
//   pts  <folder>/<photo stem>.pts      iBUG-style point file (the 30 FCPs)
//   tem  <folder>/<photo stem>.tem      WebMorph/Psychomorph template
//   csv  <file>  the London layout (data/london/fcp30.csv): subject,expression,source,x0,y0,..
//        with subject and expression from "<subject>_<expression>" photo names
//        (a name without "_" is subject <stem>, expression "neutral"), source "mien"
//   set  <file>  one training set: a subject per <subject>, its "neutral" photo the
//        neutral (else its first), the others expressive photos without a label yet;
//        paths relative to the file

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "mien/schema.h"

namespace mien::gui {

struct QueueExportFace {
  std::filesystem::path photo;
  std::filesystem::path annotation;  ///< where its points are read from (beside the photo when it does not exist)
};

struct QueueExportReport {
  std::size_t written = 0;
  std::size_t skipped = 0;            ///< incomplete or without an annotation
  std::vector<std::string> errors;    ///< each naming its file
  bool cancelled = false;
};

/// (faces done, faces in all, what is being done); return false to stop.
using QueueExportProgress = std::function<bool(std::size_t, std::size_t, const std::string&)>;

/// "pts", "tem", "csv" or "set". UsageError for another format.
QueueExportReport export_queue(const std::vector<QueueExportFace>& faces, const std::string& format,
                               const std::filesystem::path& target, const Schema& schema,
                               const QueueExportProgress& progress = {});

/// "001_neutral" -> {"001", "neutral"}; "anna" -> {"anna", "neutral"}.
std::pair<std::string, std::string> subject_and_expression(const std::filesystem::path& photo);

}  // namespace mien::gui
