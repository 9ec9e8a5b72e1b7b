#include "mien/schema.h"

#include <algorithm>
#include <set>

#include <nlohmann/json.hpp>

#include "mien/error.h"
#include "mien/json_reader.h"
#include "mien/paths.h"
#include "mien/types.h"

namespace mien {
namespace {

using nlohmann::json;

struct SchemaReader {
  std::string file;

  [[noreturn]] void fail(const std::string& where, const std::string& problem) const {
    throw FileError(file, where.empty() ? problem : where + ": " + problem);
  }

  const json& member(const json& object, const std::string& key, const std::string& where) const {
    auto it = object.find(key);
    if (it == object.end()) fail(where, "missing \"" + key + "\"");
    return *it;
  }

  std::string string_member(const json& object, const std::string& key, const std::string& where) const {
    const json& v = member(object, key, where);
    if (!v.is_string()) fail(where, "\"" + key + "\" must be a string");
    return v.get<std::string>();
  }

  /// Checked on the 64-bit value, so 4294967297 is not read as 1.
  int int_member(const json& object, const std::string& key, const std::string& where) const {
    const json& v = member(object, key, where);
    return static_cast<int>(JsonValue(v, file, where.empty() ? key : where + "." + key).integer(-1000000, 1000000));
  }

  std::vector<int> index_list(const json& object, const std::string& key, int count,
                              const std::string& where) const {
    const json& v = member(object, key, where);
    if (!v.is_array() || v.empty()) fail(where, "\"" + key + "\" must be a non-empty list of indices");
    std::vector<int> out;
    const JsonValue list(v, file, where.empty() ? key : where + "." + key);
    for (std::size_t k = 0; k < list.size(); ++k) out.push_back(static_cast<int>(list.at(k).integer(0, count - 1)));
    return out;
  }
};

}  // namespace

Schema Schema::load(const std::filesystem::path& path) {
  return from_document(read_json_file(path, kSmallJsonLimits), path.string());
}

Schema Schema::parse(const std::string& text, const std::string& file) {
  return from_document(parse_json(text, file, kSmallJsonLimits), file);
}

Schema Schema::from_document(const nlohmann::json& doc, const std::string& file) {
  const SchemaReader r{file};
  if (!doc.is_object()) r.fail("", "expected a JSON object");
  if (r.string_member(doc, "format", "") != "mien-schema") r.fail("", "\"format\" is not \"mien-schema\"");
  if (int v = r.int_member(doc, "version", ""); v != 1)
    r.fail("", "unsupported version " + std::to_string(v) + " (this build reads version 1)");

  Schema s;
  s.name_ = r.string_member(doc, "name", "");

  const json& emotions = r.member(doc, "emotions", "");
  if (!emotions.is_array() || emotions.size() != kEmotionCount) r.fail("emotions", "expected 6 names");
  for (std::size_t i = 0; i < kEmotionCount; ++i)
    if (!emotions[i].is_string() || emotions[i].get<std::string>() != kEmotionNames[i])
      r.fail("emotions[" + std::to_string(i) + "]", "expected \"" + std::string(kEmotionNames[i]) + "\"");

  std::set<std::string> groups;
  const json& group_list = r.member(doc, "groups", "");
  if (!group_list.is_array()) r.fail("groups", "must be a list of strings");
  for (const json& g : group_list) {
    if (!g.is_string()) r.fail("groups", "must hold strings");
    groups.insert(g.get<std::string>());
  }

  const json& points = r.member(doc, "points", "");
  if (!points.is_array() || points.empty()) r.fail("points", "must be a non-empty list");
  std::set<std::string> names;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string where = "points[" + std::to_string(i) + "]";
    const json& p = points[i];
    if (!p.is_object()) r.fail(where, "expected an object");
    if (r.int_member(p, "index", where) != static_cast<int>(i)) r.fail(where, "\"index\" is not " + std::to_string(i));
    SchemaPoint sp;
    sp.name = r.string_member(p, "name", where);
    sp.where = r.string_member(p, "where", where);
    sp.group = r.string_member(p, "group", where);
    if (!groups.count(sp.group)) r.fail(where, "group \"" + sp.group + "\" is not listed in \"groups\"");
    if (!names.insert(sp.name).second) r.fail(where, "duplicate name \"" + sp.name + "\"");
    sp.ibug68 = r.index_list(p, "ibug68", kIbug68Count, where);
    sp.frl189 = r.index_list(p, "frl189", kFrl189Count, where);
    s.points_.push_back(std::move(sp));
  }

  const json& frame = r.member(doc, "frame", "");
  s.frame_left_ = r.int_member(frame, "left", "frame");
  s.frame_right_ = r.int_member(frame, "right", "frame");
  const int n = static_cast<int>(s.points_.size());
  if (s.frame_left_ < 0 || s.frame_left_ >= n || s.frame_right_ < 0 || s.frame_right_ >= n ||
      s.frame_left_ == s.frame_right_)
    r.fail("frame", "\"left\" and \"right\" must be two different point indices below " + std::to_string(n));
  if (const auto c = doc.find("contours"); c != doc.end()) {
    if (!c->is_object()) r.fail("contours", "must be an object of point chains");
    for (const auto& [name, chain] : c->items()) {
      if (name == "note") continue;
      const std::vector<int> ids = r.index_list(*c, name, n, "contours");
      if (ids.size() < 2) r.fail("contours." + name, "a chain needs at least two points");
      for (std::size_t k = 0; k + 1 < ids.size(); ++k) {
        const std::pair<int, int> e{std::min(ids[k], ids[k + 1]), std::max(ids[k], ids[k + 1])};
        if (e.first == e.second) r.fail("contours." + name, "repeats point " + std::to_string(e.first));
        if (std::find(s.contour_edges_.begin(), s.contour_edges_.end(), e) == s.contour_edges_.end())
          s.contour_edges_.push_back(e);
      }
    }
  }
  return s;
}

const Schema& Schema::fcp30() {
  static const Schema schema = load(asset_path("fcp30.json"));
  return schema;
}

int Schema::index_of(const std::string& name) const {
  for (std::size_t i = 0; i < points_.size(); ++i)
    if (points_[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<int> Schema::group(const std::string& group_name) const {
  std::vector<int> out;
  for (std::size_t i = 0; i < points_.size(); ++i)
    if (points_[i].group == group_name) out.push_back(static_cast<int>(i));
  return out;
}

std::vector<std::string> Schema::group_names() const {
  // In order of first appearance, so "brows, eyes, mouth" for FCP30.
  std::vector<std::string> out;
  for (const auto& p : points_)
    if (std::find(out.begin(), out.end(), p.group) == out.end()) out.push_back(p.group);
  return out;
}

std::vector<std::pair<int, int>> Schema::mirror_pairs() const {
  // Names are dot-separated; the side is the component "L" or "R" (image sides).
  auto swap_side = [](const std::string& name) -> std::string {
    std::string out, part;
    bool swapped = false;
    auto flush = [&] {
      if (part == "L") part = "R", swapped = true;
      else if (part == "R") part = "L", swapped = true;
      out += part;
      part.clear();
    };
    for (char c : name) {
      if (c == '.') { flush(); out += '.'; }
      else part += c;
    }
    flush();
    return swapped ? out : std::string();
  };
  std::vector<std::pair<int, int>> out;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    std::string mirrored = swap_side(points_[i].name);
    if (mirrored.empty()) continue;
    int j = index_of(mirrored);
    if (j > static_cast<int>(i)) out.emplace_back(static_cast<int>(i), j);
  }
  return out;
}

}  // namespace mien
