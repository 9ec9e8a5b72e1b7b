#pragma once
// The landmark schema (FCP30), loaded from assets/fcp30.json, never hard-coded.
// See docs/fcp30.md: order, names, groups, the face-frame points and the
// iBUG-68 / FRL-189 mapping tables all come from that one file.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace mien {

/// The point counts of the two layouts a schema maps to FCP30.
inline constexpr int kIbug68Count = 68;
inline constexpr int kFrl189Count = 189;

struct SchemaPoint {
  std::string name;    ///< e.g. "eye.L.inner"
  std::string where;   ///< human description, shown by the editor
  std::string group;   ///< "brows", "eyes" or "mouth"
  /// Source indices (0-based) whose mean gives this point; one entry = a direct copy.
  std::vector<int> ibug68;
  std::vector<int> frl189;
};

class Schema {
 public:
  /// Parses and validates a schema file; FileError on any problem.
  static Schema load(const std::filesystem::path& path);
  /// load's parser on text in memory (load reads the file and calls it); `name` is the
  /// file named in messages.
  static Schema parse(const std::string& text, const std::string& name);
  /// The bundled FCP30 schema (asset_path("fcp30.json")), loaded once.
  static const Schema& fcp30();

  /// The schema's name as written in the file ("fcp30"); annotation files carry it.
  const std::string& name() const { return name_; }
  std::size_t size() const { return points_.size(); }
  const SchemaPoint& point(std::size_t i) const { return points_.at(i); }
  const std::vector<SchemaPoint>& points() const { return points_; }
  /// Index of a point name, or -1.
  int index_of(const std::string& name) const;
  /// Indices of the points in a group ("brows", "eyes", "mouth"), ascending.
  std::vector<int> group(const std::string& group_name) const;
  std::vector<std::string> group_names() const;

  /// The two points that define the face frame: inner corners of the image-left
  /// and image-right eye (FCP30: 12 and 14).
  int frame_left() const { return frame_left_; }
  int frame_right() const { return frame_right_; }

  /// Segments (i, j) the warp mesh must keep as edges: consecutive points of the
  /// schema's "contours" (the lip lines), without duplicates. May be empty.
  const std::vector<std::pair<int, int>>& contour_edges() const { return contour_edges_; }

  /// Pairs (i, j) of points that mirror each other left/right (from names L <-> R).
  std::vector<std::pair<int, int>> mirror_pairs() const;

 private:
  static Schema from_document(const nlohmann::json& doc, const std::string& name);
  std::string name_;
  std::vector<SchemaPoint> points_;
  std::vector<std::pair<int, int>> contour_edges_;
  int frame_left_ = -1;
  int frame_right_ = -1;
};

}  // namespace mien
