#include "mien/face_set.h"

#include <cmath>
#include <set>
#include <tuple>

#include "mien/error.h"
#include "mien/paths.h"
#include "text_parsing.h"

namespace fs = std::filesystem;

namespace mien {
namespace {

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(detail::trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string expected_header(std::size_t points) {
  std::string h = "subject,expression,source";
  for (std::size_t i = 0; i < points; ++i) h += ",x" + std::to_string(i) + ",y" + std::to_string(i);
  return h;
}

}  // namespace

FaceSet FaceSet::load(const fs::path& dir, const Schema& schema) {
  const fs::path csv = dir / "fcp30.csv";
  const std::string where = csv.string();
  const std::string text = read_file(csv);
  const auto lines = detail::split_lines(text);
  auto fail = [&](std::size_t line, const std::string& problem) {
    throw FileError(where, "line " + std::to_string(line) + ": " + problem);
  };
  if (lines.empty()) throw FileError(where, "file is empty");
  const std::string header = expected_header(schema.size());
  if (detail::trim(lines[0]) != header)
    fail(1, "expected the header '" + header.substr(0, 40) + "...,y" + std::to_string(schema.size() - 1) + "'");

  FaceSet set;
  set.dir_ = dir;
  const std::size_t columns = 3 + 2 * schema.size();
  std::set<std::tuple<std::string, std::string, std::string>> seen;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::size_t line_number = i + 1;
    if (detail::trim(lines[i]).empty()) continue;
    const auto cells = split_commas(lines[i]);
    if (cells.size() != columns)
      fail(line_number, "expected " + std::to_string(columns) + " columns, got " + std::to_string(cells.size()));
    FaceRecord r{std::string(cells[0]), std::string(cells[1]), std::string(cells[2]), {}};
    if (r.subject.empty() || r.expression.empty() || r.source.empty())
      fail(line_number, "subject, expression and source must not be empty");
    for (std::size_t k = 0; k < schema.size(); ++k) {
      double v[2];
      for (std::size_t c = 0; c < 2; ++c) {
        const std::string_view cell = cells[3 + 2 * k + c];
        const std::string column = (c == 0 ? "x" : "y") + std::to_string(k);
        if (!detail::parse_double(cell, v[c])) fail(line_number, column + ": expected a number, got '" + std::string(cell) + "'");
        if (!std::isfinite(v[c])) fail(line_number, column + ": non-finite coordinate '" + std::string(cell) + "'");
      }
      r.points.emplace_back(v[0], v[1]);
    }
    if (!seen.emplace(r.subject, r.expression, r.source).second)
      fail(line_number, "duplicate row for " + r.subject + "," + r.expression + "," + r.source);
    set.records_.push_back(std::move(r));
  }
  return set;
}

const FaceRecord* FaceSet::find(const std::string& subject, const std::string& expression,
                                const std::string& source) const {
  for (const FaceRecord& r : records_)
    if (r.subject == subject && r.expression == expression && r.source == source) return &r;
  return nullptr;
}

std::vector<const FaceRecord*> FaceSet::by_source(const std::string& source) const {
  std::vector<const FaceRecord*> out;
  for (const FaceRecord& r : records_)
    if (r.source == source) out.push_back(&r);
  return out;
}

std::vector<std::string> FaceSet::subjects() const {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const FaceRecord& r : records_)
    if (seen.insert(r.subject).second) out.push_back(r.subject);
  return out;
}

std::vector<FacePair> FaceSet::pairs(const std::string& source, const std::string& expression,
                                     const std::string& neutral_expression) const {
  std::vector<FacePair> out;
  for (const std::string& s : subjects()) {
    const FaceRecord* n = find(s, neutral_expression, source);
    const FaceRecord* e = find(s, expression, source);
    if (n && e) out.push_back({n, e});
  }
  return out;
}

fs::path FaceSet::image_path(const FaceRecord& r) const { return image_path(r.subject, r.expression); }

fs::path FaceSet::image_path(const std::string& subject, const std::string& expression) const {
  const fs::path full = dir_ / "images" / (subject + "_" + expression + ".jpg");
  const fs::path single = dir_ / "images" / (subject + ".jpg");
  std::error_code ec;
  if (!fs::exists(full, ec) && fs::exists(single, ec)) return single;
  return full;
}

}  // namespace mien
