#include "gui/queue_export.h"

#include <cstdio>
#include <map>
#include <optional>

#include "gui/documents.h"
#include "mien/annotation.h"
#include "mien/error.h"
#include "mien/paths.h"
#include "mien/training_set.h"

namespace mien::gui {
namespace fs = std::filesystem;

std::pair<std::string, std::string> subject_and_expression(const fs::path& photo) {
  const std::string stem = photo.stem().string();
  const auto underscore = stem.find('_');
  if (underscore == std::string::npos || underscore == 0 || underscore + 1 == stem.size()) return {stem, "neutral"};
  return {stem.substr(0, underscore), stem.substr(underscore + 1)};
}

namespace {

/// The face's points when its annotation is complete.
std::optional<Shape> complete_points(const QueueExportFace& f, const Schema& schema) {
  std::error_code ec;
  fs::path from = f.annotation;
  if (from.empty() || !fs::exists(from, ec)) from = annotation_path_for(f.photo);
  if (!fs::exists(from, ec)) return std::nullopt;
  Shape pts = read_annotation(from, schema).points;
  if (pts.size() != schema.size()) return std::nullopt;
  return pts;
}

std::string csv_header(const Schema& schema) {
  std::string h = "subject,expression,source";
  for (std::size_t i = 0; i < schema.size(); ++i) h += ",x" + std::to_string(i) + ",y" + std::to_string(i);
  return h + "\n";
}

std::string csv_row(const fs::path& photo, const Shape& pts) {
  const auto [subject, expression] = subject_and_expression(photo);
  std::string row = subject + "," + expression + ",mien";
  char number[32];
  for (const Vec2& p : pts) {
    std::snprintf(number, sizeof number, ",%.2f,%.2f", p.x, p.y);
    row += number;
  }
  return row + "\n";
}

}  // namespace

QueueExportReport export_queue(const std::vector<QueueExportFace>& faces, const std::string& format,
                               const fs::path& target, const Schema& schema, const QueueExportProgress& progress) {
  if (format != "pts" && format != "tem" && format != "csv" && format != "set")
    throw UsageError("export: unknown format '" + format + "' (pts, tem, csv, set)");
  QueueExportReport report;
  const bool per_face = format == "pts" || format == "tem";
  if (per_face) {
    std::error_code ec;
    fs::create_directories(target, ec);
    if (ec) throw FileError(target.string(), "cannot create the folder: " + ec.message());
  }
  if (!per_face && target.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(target.parent_path(), ec);
    if (ec) throw FileError(target.string(), "cannot create its folder: " + ec.message());
  }
  std::string csv = csv_header(schema);
  TrainingSet set;
  set.description = "exported from a mien queue of " + std::to_string(faces.size()) + " photos";
  std::map<std::string, std::size_t> subject_index;
  for (std::size_t k = 0; k < faces.size(); ++k) {
    const QueueExportFace& f = faces[k];
    if (progress && !progress(k, faces.size(), f.photo.filename().string())) {
      report.cancelled = true;
      return report;  // nothing half-written: each file is atomic, the csv/set are not written at all
    }
    try {
      const std::optional<Shape> pts = complete_points(f, schema);
      if (!pts) {
        ++report.skipped;
        continue;
      }
      if (per_face) {
        write_point_file(target / (f.photo.stem().string() + "." + format), *pts);
      } else if (format == "csv") {
        csv += csv_row(f.photo, *pts);
      } else {
        std::error_code ec;
        const fs::path annotation = fs::exists(f.annotation, ec) ? f.annotation : annotation_path_for(f.photo);
        const std::string subject = subject_and_expression(f.photo).first;
        auto [it, added] = subject_index.emplace(subject, set.subjects.size());
        if (added) set.subjects.push_back(Subject{subject, {}, {}, {}});
        // Every photo as an expressive entry first; each subject's neutral is picked below.
        set.subjects[it->second].expressive.push_back(ExpressiveEntry{annotation, Annotation{*pts, f.photo}, {}, false});
      }
      ++report.written;
    } catch (const std::exception& e) {
      report.errors.push_back(e.what());
    }
  }
  if (format == "csv") write_file_atomically(target, csv);
  if (format == "set") {
    for (Subject& s : set.subjects) {
      // The subject's "neutral" photo is its neutral; without one, its first photo.
      std::size_t pick = 0;
      for (std::size_t i = 0; i < s.expressive.size(); ++i)
        if (subject_and_expression(s.expressive[i].annotation.image).second == "neutral") pick = i;
      s.neutral_path = s.expressive[pick].annotation_path;
      s.neutral = s.expressive[pick].annotation;
      s.expressive.erase(s.expressive.begin() + static_cast<std::ptrdiff_t>(pick));
    }
    write_training_set(target, set, false);  // the annotations are already on disk
  }  // the annotations are already on disk
  if (progress) progress(faces.size(), faces.size(), "done");
  return report;
}

}  // namespace mien::gui
