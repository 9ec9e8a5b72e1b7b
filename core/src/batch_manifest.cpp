#include "mien/batch_manifest.h"
#include "mien/output_mark.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "mien/emotion.h"
#include "mien/error.h"
#include "mien/paths.h"
#include "text_parsing.h"

namespace fs = std::filesystem;

namespace mien {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// One CSV line into fields: ',' separates, "..." quotes ("" is a quote). Returns false
/// (with `problem` set) for an unterminated quote.
bool split_csv_line(std::string_view line, std::vector<std::string>& fields, std::string& problem) {
  fields.clear();
  std::string field;
  bool quoted = false, was_quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') field += '"', ++i;
      else if (c == '"') quoted = false;
      else field += c;
    } else if (c == '"' && detail::trim(field).empty()) {
      quoted = was_quoted = true;
      field.clear();
    } else if (c == ',') {
      fields.push_back(was_quoted ? field : std::string(detail::trim(field)));
      field.clear();
      was_quoted = false;
    } else {
      field += c;
    }
  }
  if (quoted) {
    problem = "unterminated quote";
    return false;
  }
  fields.push_back(was_quoted ? field : std::string(detail::trim(field)));
  return true;
}

fs::path resolve(const fs::path& base, const std::string& p) {
  const fs::path path(p);
  return path.is_absolute() ? path : base / path;
}

/// Refuses two rows that write the same file: the second would silently replace the first.
void check_outputs_unique(const std::vector<BatchRow>& rows, const std::string& file) {
  std::map<fs::path, const BatchRow*> seen;
  for (const auto& r : rows) {
    const fs::path key = r.output.lexically_normal();
    if (auto [it, inserted] = seen.emplace(key, &r); !inserted)
      throw FileError(file, r.where + ": writes " + r.output.string() + ", as " + it->second->where + " does already");
  }
}

std::vector<BatchRow> read_csv_manifest(const fs::path& manifest) {
  const std::string file = manifest.string();
  const std::string text = read_file(manifest);
  const fs::path base = manifest.parent_path();
  std::vector<std::string> header, fields;
  std::map<std::string, std::size_t> column;
  std::vector<BatchRow> rows;
  std::string problem;
  int line_number = 0;
  for (std::string_view raw : detail::split_lines(text)) {
    ++line_number;
    const std::string_view line = detail::trim(raw);
    if (line.empty() || line.front() == '#') continue;
    const std::string where = "line " + std::to_string(line_number);
    if (!split_csv_line(line, fields, problem)) throw FileError(file, where + ": " + problem);
    if (header.empty()) {
      header = fields;
      for (std::size_t i = 0; i < header.size(); ++i) {
        const std::string name = lower(header[i]);
        const bool known = name == "face" || name == "annotation" || name == "emotion" || name == "output" ||
                           emotion_index(name) >= 0;
        if (!known)
          throw FileError(file, where + ": unknown column '" + header[i] +
                                    "' (columns: face, annotation, emotion or the six emotion names, output)");
        if (!column.emplace(name, i).second) throw FileError(file, where + ": column '" + header[i] + "' twice");
      }
      if (!column.count("face") || !column.count("output"))
        throw FileError(file, where + ": the header needs the columns face and output (and emotion, or one "
                                      "column per emotion name)");
      bool per_slider = false;
      for (auto name : kEmotionNames) per_slider = per_slider || column.count(std::string(name));
      if (column.count("emotion") && per_slider)
        throw FileError(file, where + ": give the emotion either as one 'emotion' column or as per-emotion "
                                      "columns, not both");
      continue;
    }
    if (fields.size() != header.size())
      throw FileError(file, where + ": " + std::to_string(fields.size()) + " fields, the header has " +
                                std::to_string(header.size()));
    const auto cell = [&](const std::string& name) -> std::string {
      const auto it = column.find(name);
      return it == column.end() ? std::string() : fields[it->second];
    };
    BatchRow row;
    row.where = manifest.filename().string() + " " + where;
    if (cell("face").empty()) throw FileError(file, where + ": empty face");
    if (cell("output").empty()) throw FileError(file, where + ": empty output");
    row.face = resolve(base, cell("face"));
    row.output = resolve(base, cell("output"));
    if (!cell("annotation").empty()) row.annotation = resolve(base, cell("annotation"));
    try {
      if (column.count("emotion")) {
        row.emotion = parse_emotion(cell("emotion"));
      } else {
        for (std::size_t i = 0; i < kEmotionCount; ++i) {
          const std::string v = cell(std::string(kEmotionNames[i]));
          if (!v.empty()) row.emotion[i] = parse_emotion_value(v, kEmotionNames[i]);
        }
      }
    } catch (const UsageError& e) {
      throw FileError(file, where + ": " + e.what());
    }
    rows.push_back(std::move(row));
  }
  if (header.empty()) throw FileError(file, "empty manifest: expected a header row (face,annotation,emotion,output)");
  return rows;
}

EmotionVector emotion_from_json(const nlohmann::json& v) {
  if (v.is_string()) return parse_emotion(v.get<std::string>());
  EmotionVector e{};
  if (v.is_object()) {
    for (const auto& [name, value] : v.items()) {
      const int i = emotion_index(name);
      if (i < 0) throw UsageError("unknown emotion '" + name + "'");
      if (!value.is_number()) throw UsageError(name + ": expected a number");
      e[static_cast<std::size_t>(i)] = parse_emotion_value(value.dump(), name);
    }
    return e;
  }
  if (v.is_array()) {
    if (v.size() != kEmotionCount) throw UsageError("expected 6 numbers, got " + std::to_string(v.size()));
    for (std::size_t i = 0; i < kEmotionCount; ++i) {
      if (!v[i].is_number()) throw UsageError(std::string(kEmotionNames[i]) + ": expected a number");
      e[i] = parse_emotion_value(v[i].dump(), kEmotionNames[i]);
    }
    return e;
  }
  if (v.is_null()) return e;
  throw UsageError("expected \"happy=1\", {\"happy\": 1} or six numbers");
}

std::vector<BatchRow> read_json_manifest(const fs::path& manifest) {
  const std::string file = manifest.string();
  const fs::path base = manifest.parent_path();
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(read_file(manifest));
  } catch (const nlohmann::json::exception& e) {
    throw FileError(file, std::string("not valid JSON: ") + e.what());
  }
  const nlohmann::json* list = &doc;
  if (doc.is_object() && doc.contains("rows")) list = &doc["rows"];
  if (!list->is_array()) throw FileError(file, "expected an array of rows, or {\"rows\": [...]}");
  std::vector<BatchRow> rows;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const auto& r = (*list)[i];
    const std::string where = "row " + std::to_string(i + 1);
    if (!r.is_object()) throw FileError(file, where + ": expected an object");
    for (const auto& [key, value] : r.items())
      if (key != "face" && key != "annotation" && key != "emotion" && key != "output")
        throw FileError(file, where + ": unknown key '" + key + "' (keys: face, annotation, emotion, output)");
    const auto text = [&](const char* key) -> std::string {
      if (!r.contains(key) || r[key].is_null()) return {};
      if (!r[key].is_string()) throw FileError(file, where + ": " + key + " must be a string");
      return r[key].get<std::string>();
    };
    BatchRow row;
    row.where = manifest.filename().string() + " " + where;
    if (text("face").empty()) throw FileError(file, where + ": no face");
    if (text("output").empty()) throw FileError(file, where + ": no output");
    row.face = resolve(base, text("face"));
    row.output = resolve(base, text("output"));
    if (!text("annotation").empty()) row.annotation = resolve(base, text("annotation"));
    try {
      if (r.contains("emotion")) row.emotion = emotion_from_json(r["emotion"]);
    } catch (const UsageError& e) {
      throw FileError(file, where + ": emotion: " + e.what());
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

std::vector<BatchRow> read_batch_manifest(const fs::path& manifest) {
  const std::string ext = lower(manifest.extension().string());
  std::vector<BatchRow> rows;
  if (ext == ".csv") rows = read_csv_manifest(manifest);
  else if (ext == ".json") rows = read_json_manifest(manifest);
  else throw UsageError("manifest " + manifest.string() + ": expected a .csv or .json file");
  if (rows.empty()) throw FileError(manifest.string(), "no rows");
  check_outputs_unique(rows, manifest.string());
  return rows;
}

std::vector<EmotionVector> parse_emotion_list(const std::string& text) {
  std::vector<EmotionVector> out;
  std::size_t start = 0, n = 0;
  while (true) {
    const std::size_t end = text.find(';', start);
    const std::string item(detail::trim(std::string_view(text).substr(start, end == std::string::npos ? std::string::npos : end - start)));
    ++n;
    if (item.empty()) throw UsageError("emotion list: entry " + std::to_string(n) + " is empty");
    try {
      out.push_back(item == "neutral" ? EmotionVector{} : parse_emotion(item));
    } catch (const UsageError& e) {
      throw UsageError("emotion list entry " + std::to_string(n) + " '" + item + "': " + e.what());
    }
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

std::string emotion_label(const EmotionVector& emotion) {
  std::string out;
  for (std::size_t i = 0; i < kEmotionCount; ++i) {
    if (emotion[i] == 0.0) continue;
    char value[32];
    std::snprintf(value, sizeof value, "%g", emotion[i]);
    if (!out.empty()) out += '_';
    out += kEmotionNames[i];
    out += value;
  }
  return out.empty() ? "neutral" : out;
}

std::vector<fs::path> list_face_photos(const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw FileError(folder.string(), "not a folder of face photos");
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    if (!entry.is_regular_file()) continue;
    const std::string ext = lower(entry.path().extension().string());
    // A batch writing into (or run again on) its own folder must not take its outputs for faces.
    if ((ext == ".png" || ext == ".jpg" || ext == ".jpeg") && !is_mien_output(entry.path())) out.push_back(entry.path());
  }
  if (ec) throw FileError(folder.string(), "cannot read the folder: " + ec.message());
  if (out.empty()) throw FileError(folder.string(), "no face photos here (.png, .jpg or .jpeg)");
  std::sort(out.begin(), out.end());
  return out;
}

std::optional<fs::path> annotation_beside(const fs::path& photo) {
  const fs::path stem = photo.parent_path() / photo.stem();
  for (const char* ext : {".fcp.json", ".json", ".pts", ".tem"}) {
    fs::path candidate = stem;
    candidate += ext;
    if (fs::is_regular_file(candidate)) return candidate;
  }
  return std::nullopt;
}

std::vector<BatchRow> cross_product_rows(const std::vector<fs::path>& faces, const std::vector<EmotionVector>& emotions,
                                         const fs::path& out_dir) {
  std::vector<BatchRow> rows;
  for (const auto& face : faces) {
    const auto annotation = annotation_beside(face);
    for (const auto& e : emotions) {
      BatchRow row;
      row.face = face;
      row.annotation = annotation;
      row.emotion = e;
      row.output = out_dir / (face.stem().string() + "_" + emotion_label(e) + ".png");
      row.where = face.filename().string() + " x " + format_emotion(e);
      rows.push_back(std::move(row));
    }
  }
  check_outputs_unique(rows, out_dir.string());
  return rows;
}

}  // namespace mien
