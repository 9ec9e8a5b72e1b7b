#pragma once
// What several commands share: the bundled defaults, loading a face with its points,
// and running a warp on the chosen backend (with the GL -> CPU fallback).

#include <filesystem>
#include <string>
#include <vector>

#include "mien/defaults.h"
#include "mien/image.h"
#include "mien/mesh.h"
#include "mien/synthesis.h"
#include "mien/types.h"

namespace mien::cli {

using mien::kDefaultFace;        // mien/defaults.h
using mien::kDefaultFacePoints;
using mien::kDefaultModel;

enum class Backend { cpu, gl };

class ArgParser;

/// A neutral face and its FCP file, as the --face / --fcp options chose them.
struct FaceFiles {
  std::string image;
  std::string points;
};

/// Reads --face and --fcp: both default to the bundled face; a --face without --fcp is
/// a UsageError (another photo's points would be silently wrong).
FaceFiles face_files(const ArgParser& parser);

/// A neutral face as the commands need it: photo and FCPs loaded and checked to fit.
struct NeutralFace {
  FaceFiles files;
  Image image;
  Shape points;  ///< pixels, FCP30
};

/// face_files + load_image (`channels` 0 keeps the file's) + read_fcp30 + check_points_fit.
NeutralFace load_neutral_face(const ArgParser& parser, int channels = 0);

/// "cpu" | "gl"; UsageError otherwise.
Backend parse_backend(const std::string& name);

/// Warps on the chosen backend. When GL is asked for but cannot be had, prints a
/// warning naming the reason to stderr and uses the CPU warper (never a wrong image).
/// `used` (optional) receives the backend that actually ran.
Image warp_on(Backend backend, const Image& source, const std::vector<Vec2>& from,
              const std::vector<Vec2>& to, const std::vector<Triangle>& triangles,
              Backend* used = nullptr);

/// render_face on the chosen backend, with warp_on's fallback: the rig's mesh warped,
/// then the mouth layer composited over it.
Image render_on(Backend backend, const Image& photo, const FaceRig& rig, const SynthesizedFace& face,
                Backend* used = nullptr);

/// Checks the points lie within the image (a face's FCPs: `margin_fraction` 0.02 of the
/// image size) or within a generous margin of it (a bare warp's points: 0.5), so a
/// swapped or wrong annotation file is caught with a message rather than warped into
/// nonsense. FileError naming the file and the first point outside.
void check_points_fit(const Shape& points, const Image& image, const std::string& points_path,
                      double margin_fraction = 0.02);

/// UsageError unless `path` ends in `extension` (".png", ".json"): the extension of an
/// output picks its format, so one we cannot write is refused before any work is done.
void require_extension(const std::string& path, const std::string& extension, const std::string& option);

/// UsageError unless `path` is a point file we can write (.json, .pts, .tem).
void require_point_extension(const std::string& path, const std::string& option);

/// FileError naming the file and both indices when two points coincide (within 1e-6
/// px): a mesh over them would have a collapsed triangle and tear the image.
void check_distinct_points(const Shape& points, const std::string& points_path);

}  // namespace mien::cli
