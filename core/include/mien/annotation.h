#pragma once
// Landmark annotations and their file formats.
//
// Formats (the extension picks the format, for reading and writing):
//   .json  mien's own: {"format":"mien-annotation","version":1,"schema":"fcp30",
//          "image":"relative/or/absolute.png","points":[[x,y],...], "placed":N}
//          Points in pixels. A partly annotated face stores only the first `placed`
//          points (points are clicked in schema order).
//   .pts   iBUG/300-W: "version: 1 / n_points: N / { x y ... }". On disk .pts files
//          number pixels with centres at integers (menpo/dlib): we add 0.5 on read and
//          subtract 0.5 on write, here and nowhere else.
//   .tem   WebMorph/Psychomorph: first line the count, then "x\ty" lines, then line
//          definitions (kept verbatim when we re-write a file we read; checked on
//          reading, because a cut .tem is only recognisable there). Pixel corners at
//          integers, like ours.
// Numbers are written with the shortest text that reads back as the same double, so
// every round trip is bit-exact (for .pts: for coordinates >= 0.25 px, where the
// -0.5 / +0.5 pair is exact in floating point).
// Point counts: 30 = FCP30 in schema order; 68 = iBUG-68; 189 = FRL-189. The latter two
// map to FCP30 through the tables in the schema (fcp30.md).

#include <filesystem>
#include <optional>
#include <string>

#include "mien/schema.h"
#include "mien/types.h"

namespace mien {

enum class PointLayout { fcp30, ibug68, frl189, other };

/// Coordinates a point file may hold, pixels, either sign: far beyond the largest image
/// (16384 px); a value past it is a corrupt file, not a face, and would overflow the
/// squares of the face-frame and mesh computations.
inline constexpr double kMaxCoordinate = 1e6;

/// A point file as read: its points in pixels and what layout their count implies.
struct PointSet {
  Shape points;
  PointLayout layout = PointLayout::other;
  std::string tem_lines;  ///< .tem trailer (line definitions), kept for round trips
};

struct Annotation {
  Shape points;                      ///< pixels, schema order; size() may be < schema size
  std::filesystem::path image;       ///< as written in the file (relative to it) or empty
  std::size_t placed() const { return points.size(); }
  bool complete(const Schema& schema = Schema::fcp30()) const {
    return points.size() == schema.size();
  }
};

/// Reads any supported point file. FileError for a missing file, bad syntax, a
/// non-finite coordinate or a count that the format header contradicts.
PointSet read_point_file(const std::filesystem::path& path);
/// The same parser on bytes already in memory (read_point_file reads the file and calls
/// it; the fuzz targets call it directly). `name` gives the format (its extension) and
/// the file named in messages; nothing is read from disk.
PointSet parse_point_file(const std::string& text, const std::filesystem::path& name);

/// Reads a point file and returns FCP30 (mapping 68/189-point files through the schema).
/// FileError when the file cannot give exactly schema.size() points.
Shape read_fcp30(const std::filesystem::path& path, const Schema& schema = Schema::fcp30());

/// Maps an iBUG-68 or FRL-189 shape to FCP30.
Shape map_to_fcp30(const Shape& points, PointLayout layout, const Schema& schema = Schema::fcp30());

/// Writes points in the format named by the extension, atomically.
void write_point_file(const std::filesystem::path& path, const Shape& points,
                      const std::string& tem_lines = {});

/// mien JSON annotations (partial annotations allowed).
Annotation read_annotation(const std::filesystem::path& path, const Schema& schema = Schema::fcp30());
/// read_annotation's parser on bytes in memory (`name`: format and messages, as above).
Annotation parse_annotation(const std::string& text, const std::filesystem::path& name,
                            const Schema& schema = Schema::fcp30());
void write_annotation(const std::filesystem::path& path, const Annotation& a);

}  // namespace mien
