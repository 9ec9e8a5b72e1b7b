#pragma once
// What several commands share: the bundled defaults, loading a face with its points,
// and running a warp on the chosen backend (with the GL -> CPU fallback).

#include <filesystem>
#include <string>
#include <vector>

#include "mien/image.h"
#include "mien/mesh.h"
#include "mien/types.h"

namespace mien::cli {

/// Bundled defaults, relative to the asset directory (paths.h).
inline constexpr const char* kDefaultFace = "faces/astronaut.png";
inline constexpr const char* kDefaultFacePoints = "faces/astronaut.fcp.json";
inline constexpr const char* kDefaultModel = "models/additive.json";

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

/// "cpu" | "gl"; UsageError otherwise.
Backend parse_backend(const std::string& name);

/// Warps on the chosen backend. When GL is asked for but cannot be had, prints a
/// warning naming the reason to stderr and uses the CPU warper (never a wrong image).
/// `used` (optional) receives the backend that actually ran.
Image warp_on(Backend backend, const Image& source, const std::vector<Vec2>& from,
              const std::vector<Vec2>& to, const std::vector<Triangle>& triangles,
              Backend* used = nullptr);

/// Checks the points lie within (a generous margin of) the image, so a swapped or
/// wrong annotation file is caught with a message rather than warped into nonsense.
void check_points_fit(const Shape& points, const Image& image, const std::string& points_path);

}  // namespace mien::cli
