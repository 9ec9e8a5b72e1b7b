#include "mien/annotation.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "mien/error.h"
#include "mien/json_reader.h"
#include "mien/paths.h"
#include "mien/schema.h"
#include "annotation_json.h"
#include "text_parsing.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace mien {
namespace {

constexpr std::size_t kFcp30Count = 30;

// .pts files put pixel centres at integers; mien puts them at +0.5. The conversion
// happens in read_pts and write_pts only.
constexpr double kPtsToMienOffset = 0.5;

PointLayout layout_of_count(std::size_t n) {
  switch (n) {
    case kFcp30Count: return PointLayout::fcp30;
    case kIbug68Count: return PointLayout::ibug68;
    case kFrl189Count: return PointLayout::frl189;
    default: return PointLayout::other;
  }
}

const char* layout_name(PointLayout layout) {
  switch (layout) {
    case PointLayout::fcp30: return "fcp30";
    case PointLayout::ibug68: return "ibug68";
    case PointLayout::frl189: return "frl189";
    case PointLayout::other: break;
  }
  return "none";
}

std::string lower_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string quoted(std::string_view s) {
  constexpr std::size_t kMaxShown = 40;
  std::string out(s.substr(0, kMaxShown));
  if (s.size() > kMaxShown) out += "...";
  return "'" + out + "'";
}

[[noreturn]] void fail_line(const fs::path& path, std::size_t line_number, const std::string& problem) {
  throw FileError(path.string(), "line " + std::to_string(line_number) + ": " + problem);
}

/// A line holding exactly "x y" (spaces or tabs), finite. line_number is 1-based.
Vec2 parse_xy_line(const fs::path& path, std::size_t line_number, std::string_view line) {
  const auto tokens = detail::split_ws(line);
  if (tokens.size() != 2)
    fail_line(path, line_number, "expected 2 numbers, got " + quoted(detail::trim(line)));
  double v[2];
  for (int k = 0; k < 2; ++k) {
    if (!detail::parse_double(tokens[static_cast<std::size_t>(k)], v[k]))
      fail_line(path, line_number, "expected 2 numbers, got " + quoted(detail::trim(line)));
    if (!std::isfinite(v[k])) fail_line(path, line_number, "non-finite coordinate " + quoted(tokens[static_cast<std::size_t>(k)]));
    if (std::abs(v[k]) > kMaxCoordinate)
      fail_line(path, line_number, "coordinate " + quoted(tokens[static_cast<std::size_t>(k)]) + " is beyond +-1e6 px");
  }
  return {v[0], v[1]};
}

// ---- .pts -------------------------------------------------------------------------

Shape read_pts(const fs::path& path, const std::string& text) {
  const auto lines = detail::split_lines(text);
  long declared = -1;
  std::size_t i = 0;
  // Header: "key: value" lines up to the opening brace.
  for (; i < lines.size(); ++i) {
    const std::string_view line = detail::trim(lines[i]);
    if (line.empty()) continue;
    if (line == "{") break;
    const auto colon = line.find(':');
    if (colon == std::string_view::npos) fail_line(path, i + 1, "expected 'key: value' or '{', got " + quoted(line));
    const std::string_view key = detail::trim(line.substr(0, colon));
    const std::string_view value = detail::trim(line.substr(colon + 1));
    if (key == "n_points") {
      if (!detail::parse_int(value, declared) || declared < 0)
        fail_line(path, i + 1, "n_points must be a non-negative integer, got " + quoted(value));
    }
  }
  if (i == lines.size()) throw FileError(path.string(), "no '{' opening the point list");
  if (declared < 0) throw FileError(path.string(), "the header has no n_points line");
  Shape points;
  for (++i; i < lines.size(); ++i) {
    const std::string_view line = detail::trim(lines[i]);
    if (line.empty()) continue;
    if (line == "}") break;
    const Vec2 p = parse_xy_line(path, i + 1, line);
    points.emplace_back(p.x + kPtsToMienOffset, p.y + kPtsToMienOffset);
  }
  if (i == lines.size()) throw FileError(path.string(), "no '}' closing the point list (truncated file?)");
  for (std::size_t k = i + 1; k < lines.size(); ++k)
    if (!detail::trim(lines[k]).empty())
      fail_line(path, k + 1, "text after the '}' that closes the point list: " + quoted(detail::trim(lines[k])));
  if (points.size() != static_cast<std::size_t>(declared))
    throw FileError(path.string(), "header says n_points: " + std::to_string(declared) + " but the file lists " +
                                       std::to_string(points.size()) + " points");
  return points;
}

std::string write_pts(const Shape& points) {
  std::string out = "version: 1\nn_points: " + std::to_string(points.size()) + "\n{\n";
  for (Vec2 p : points)
    out += detail::format_double(p.x - kPtsToMienOffset) + " " + detail::format_double(p.y - kPtsToMienOffset) + "\n";
  out += "}\n";
  return out;
}

// ---- .tem -------------------------------------------------------------------------

/// The line definitions after the points: a count L, then per line three lines
/// ("closed" flag, point count n, n point indices). .tem has no end marker for its
/// points, so a cut file is recognised here: a missing or incomplete trailer is an
/// error. Anything after the L definitions is kept without being checked.
void check_tem_lines(const fs::path& path, std::size_t points_end_line, const std::string& trailer,
                     std::size_t point_count) {
  const auto lines = detail::split_lines(trailer);
  std::size_t i = 0;
  auto next = [&](const char* what) -> std::string_view {
    if (i >= lines.size())
      throw FileError(path.string(), std::string("line definitions end early: expected ") + what + " at line " +
                                         std::to_string(points_end_line + i + 1) + " (truncated file?)");
    return detail::trim(lines[i++]);
  };
  auto number = [&](std::string_view token, const char* what) {
    long v = -1;
    if (!detail::parse_int(token, v) || v < 0)
      fail_line(path, points_end_line + i, std::string("expected ") + what + ", got " + quoted(token));
    return v;
  };
  const long count = number(next("the number of line definitions"), "the number of line definitions");
  for (long l = 0; l < count; ++l) {
    number(next("a line's closed flag"), "a line's closed flag (0 or 1)");
    const long n = number(next("a line's point count"), "a line's point count");
    const auto indices = detail::split_ws(next("a line's point indices"));
    if (indices.size() != static_cast<std::size_t>(n))
      fail_line(path, points_end_line + i,
                "expected " + std::to_string(n) + " point indices, got " + std::to_string(indices.size()));
    for (std::string_view index : indices)
      if (number(index, "a point index") >= static_cast<long>(point_count))
        fail_line(path, points_end_line + i,
                  "point index " + std::string(index) + " is not below the point count " + std::to_string(point_count));
  }
}

PointSet read_tem(const fs::path& path, const std::string& text) {
  // Line-oriented: the first line is the count, then one "x<TAB>y" per point, then
  // the line definitions, which are kept as they are (including their line breaks).
  std::size_t pos = 0;
  std::size_t line_number = 0;
  auto next_line = [&](std::string_view& line) {
    if (pos >= text.size()) return false;
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    line = std::string_view(text).substr(pos, end - pos);
    pos = std::min(end + 1, text.size());
    ++line_number;
    return true;
  };
  std::string_view line;
  if (!next_line(line)) throw FileError(path.string(), "file is empty");
  long declared = -1;
  if (!detail::parse_int(detail::trim(line), declared) || declared < 0)
    fail_line(path, 1, "expected the point count, got " + quoted(detail::trim(line)));
  PointSet set;
  for (long k = 0; k < declared; ++k) {
    if (!next_line(line))
      throw FileError(path.string(), "header says " + std::to_string(declared) + " points but the file ends after " +
                                         std::to_string(k));
    set.points.push_back(parse_xy_line(path, line_number, line));
  }
  set.tem_lines = text.substr(pos);
  check_tem_lines(path, line_number, set.tem_lines, set.points.size());
  set.layout = layout_of_count(set.points.size());
  return set;
}

std::string write_tem(const Shape& points, const std::string& tem_lines) {
  std::string out = std::to_string(points.size()) + "\n";
  for (Vec2 p : points) out += detail::format_double(p.x) + "\t" + detail::format_double(p.y) + "\n";
  // Without line definitions from a file we read, say "no lines" so that
  // Psychomorph/WebMorph still find a well-formed trailer.
  out += tem_lines.empty() ? std::string("0\n") : tem_lines;
  return out;
}

// ---- mien JSON -------------------------------------------------------------------

struct JsonPoints {
  Shape points;
  std::string schema;
  fs::path image;
};

JsonPoints read_json_points(const fs::path& path, const std::string& text) {
  const json doc = parse_json(text, path.string(), kSmallJsonLimits);
  detail::AnnotationJson a = detail::annotation_from_json(doc, path.string(), "", true);
  return {std::move(a.annotation.points), std::move(a.schema), std::move(a.annotation.image)};
}

std::string write_json_points(const Shape& points, const std::string& schema, const fs::path& image) {
  return detail::annotation_json_text(detail::annotation_to_json(points, schema, image));
}

void check_finite(const fs::path& path, const Shape& points) {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!std::isfinite(points[i].x) || !std::isfinite(points[i].y))
      throw FileError(path.string(), "cannot write: point " + std::to_string(i) + " has a non-finite coordinate");
}

}  // namespace

namespace {

void check_point_extension(const fs::path& path) {
  const std::string ext = lower_extension(path);
  if (ext != ".json" && ext != ".pts" && ext != ".tem")
    throw FileError(path.string(), "unknown point file extension '" + ext + "' (expected .json, .pts or .tem)");
}

/// FCP30 from a parsed point file (read_fcp30's rule).
Shape fcp30_of(const PointSet& set, const fs::path& path, const Schema& schema);

}  // namespace

PointSet read_point_file(const fs::path& path) {
  check_point_extension(path);
  return parse_point_file(read_file(path), path);
}

PointSet parse_point_file(const std::string& text, const fs::path& path) {
  check_point_extension(path);
  const std::string ext = lower_extension(path);
  PointSet set;
  if (ext == ".tem") return read_tem(path, text);
  set.points = ext == ".pts" ? read_pts(path, text) : read_json_points(path, text).points;
  set.layout = layout_of_count(set.points.size());
  return set;
}

Shape map_to_fcp30(const Shape& points, PointLayout layout, const Schema& schema) {
  const std::size_t expected = layout == PointLayout::ibug68   ? kIbug68Count
                               : layout == PointLayout::frl189 ? kFrl189Count
                                                               : schema.size();
  if (layout == PointLayout::other || points.size() != expected)
    throw DataError(std::string("map to FCP30: layout ") + layout_name(layout) + " needs " +
                    std::to_string(expected) + " points, got " + std::to_string(points.size()));
  if (layout == PointLayout::fcp30) return points;
  Shape out;
  out.reserve(schema.size());
  for (const SchemaPoint& sp : schema.points()) {
    const std::vector<int>& sources = layout == PointLayout::ibug68 ? sp.ibug68 : sp.frl189;
    Vec2 sum{0.0, 0.0};
    for (int s : sources) sum += points[static_cast<std::size_t>(s)];
    out.push_back(sum / static_cast<double>(sources.size()));
  }
  return out;
}

Shape read_fcp30(const fs::path& path, const Schema& schema) {
  return fcp30_of(read_point_file(path), path, schema);
}

namespace {

Shape fcp30_of(const PointSet& set, const fs::path& path, const Schema& schema) {
  if (set.points.size() != schema.size() && set.layout != PointLayout::ibug68 && set.layout != PointLayout::frl189)
    throw FileError(path.string(), "has " + std::to_string(set.points.size()) + " points; expected " +
                                       std::to_string(schema.size()) + " (FCP30), 68 (iBUG) or 189 (FRL)");
  const PointLayout layout = set.points.size() == schema.size() ? PointLayout::fcp30 : set.layout;
  return map_to_fcp30(set.points, layout, schema);
}

}  // namespace

void write_point_file(const fs::path& path, const Shape& points, const std::string& tem_lines) {
  const std::string ext = lower_extension(path);
  check_finite(path, points);
  std::string text;
  if (ext == ".pts") text = write_pts(points);
  else if (ext == ".tem") text = write_tem(points, tem_lines);
  else if (ext == ".json") text = write_json_points(points, layout_name(layout_of_count(points.size())), {});
  else throw FileError(path.string(), "unknown point file extension '" + ext + "' (expected .json, .pts or .tem)");
  write_file_atomically(path, text);
}

Annotation read_annotation(const fs::path& path, const Schema& schema) {
  if (lower_extension(path) != ".json") return Annotation{read_fcp30(path, schema), {}};
  return parse_annotation(read_file(path), path, schema);
}

Annotation parse_annotation(const std::string& text, const fs::path& path, const Schema& schema) {
  if (lower_extension(path) != ".json") return Annotation{fcp30_of(parse_point_file(text, path), path, schema), {}};
  JsonPoints j = read_json_points(path, text);
  if (!j.schema.empty() && j.schema != schema.name())
    throw FileError(path.string(), "annotation uses schema \"" + j.schema + "\", expected \"" + schema.name() + "\"");
  if (j.points.size() > schema.size())
    throw FileError(path.string(), "has " + std::to_string(j.points.size()) + " points; the " + schema.name() +
                                       " schema has " + std::to_string(schema.size()));
  return Annotation{std::move(j.points), std::move(j.image)};
}

void write_annotation(const fs::path& path, const Annotation& a) {
  if (lower_extension(path) != ".json") {
    write_point_file(path, a.points);
    return;
  }
  check_finite(path, a.points);
  write_file_atomically(path, write_json_points(a.points, Schema::fcp30().name(), a.image));
}

}  // namespace mien

namespace mien::detail {

AnnotationJson annotation_from_json(const json& doc, const std::string& file, const std::string& where,
                                    bool require_header) {
  JsonValue a(doc, file, where);
  a.expect_object();
  if (require_header || a.has("format")) a["format"].expect_string("mien-annotation");
  if (require_header || a.has("version")) a["version"].integer(1, 1);
  AnnotationJson out;
  if (const auto schema = a.optional("schema")) out.schema = schema->string();
  if (const auto image = a.optional("image")) out.annotation.image = image->string();
  JsonValue pts = a["points"];
  pts.expect_array();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    // JSON has no NaN: writers turn it into null, which is refused here.
    const std::vector<double> xy = pts.at(i).numbers(2, -kMaxCoordinate, kMaxCoordinate);
    out.annotation.points.emplace_back(xy[0], xy[1]);
  }
  if (const auto placed = a.optional("placed")) {
    const auto n = static_cast<std::int64_t>(out.annotation.points.size());
    if (placed->integer(0, std::numeric_limits<std::int64_t>::max()) != n)
      placed->fail("is " + std::to_string(placed->integer(0, std::numeric_limits<std::int64_t>::max())) +
                   " but \"points\" holds " + std::to_string(n) + " points");
  }
  return out;
}

nlohmann::ordered_json annotation_to_json(const Shape& points, const std::string& schema, const fs::path& image) {
  nlohmann::ordered_json pts = nlohmann::ordered_json::array();
  for (Vec2 p : points) pts.push_back({p.x, p.y});
  return {{"format", "mien-annotation"}, {"version", 1}, {"schema", schema},
          {"image", image.generic_string()}, {"placed", points.size()}, {"points", pts}};
}

std::string annotation_json_text(const nlohmann::ordered_json& doc) {
  // nlohmann prints doubles with the shortest text that reads back exactly.
  std::string out = "{\n";
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    if (it.key() == "points") continue;
    out += "  " + nlohmann::ordered_json(it.key()).dump() + ": " + it.value().dump() + ",\n";
  }
  const auto& pts = doc.at("points");
  out += "  \"points\": [";
  for (std::size_t i = 0; i < pts.size(); ++i) out += (i ? ",\n    " : "\n    ") + pts[i].dump();
  out += pts.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

}  // namespace mien::detail
