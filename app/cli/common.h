#pragma once
// What several commands share: the bundled defaults, loading a face with its points,
// and running a warp on the chosen backend (with the GL -> CPU fallback).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cli/auto_place.h"
#include "mien/defaults.h"
#include "mien/image.h"
#include "mien/mesh.h"
#include "mien/point_checks.h"
#include "mien/synthesis.h"
#include "mien/types.h"

namespace mien::cli {

using mien::kDefaultFace;        // mien/defaults.h
using mien::kDefaultFacePoints;
using mien::kDefaultModel;
using mien::check_points_fit;  // mien/point_checks.h
using mien::check_distinct_points;

enum class Backend { cpu, gl };

class ArgParser;

/// A neutral face and its FCP file, as the --face / --fcp options chose them.
struct FaceFiles {
  std::string image;
  std::string points;  ///< empty: place the FCPs automatically
  bool beside = false; ///< `points` was found beside the photo, not named by --fcp
};

/// Reads --face and --fcp: both default to the bundled face. A --face without --fcp takes
/// the annotation saved beside the photo (annotation_beside: what the app and `mien batch`
/// use, so a hand-corrected annotation is never silently replaced by dlib's guess), else
/// leaves `points` empty (placed automatically); `--fcp auto` or --face-index always
/// places them automatically. --face-index with an --fcp file is a UsageError (there is
/// nothing to pick from).
FaceFiles face_files(const ArgParser& parser);

/// The --fcp option's help text for commands that take --face: `formats` says which files
/// (".json, .pts or .tem"), the rest is the rule face_files applies.
std::string fcp_option_help(const std::string& formats);

/// The options every command that loads a neutral face offers besides --face/--fcp.
void add_face_index_option(ArgParser& parser);

/// A neutral face as the commands need it: photo and FCPs loaded and checked to fit.
struct NeutralFace {
  FaceFiles files;
  Image image;
  Shape points;  ///< pixels, FCP30
  std::optional<AutoPlacement> placed;  ///< set when the FCPs were placed automatically
};

/// face_files + load_image (`channels` 0 keeps the file's) + read_fcp30 (or, without
/// --fcp, place_fcps with --face-index, saying so on stderr) + check_points_fit
/// + check_distinct_points.
NeutralFace load_neutral_face(const ArgParser& parser, int channels = 0);

/// The --warp option's help text, shared by every command that warps a face.
std::string warp_option_help();

/// The --no-texture flag's help text (synth, sheet).
std::string texture_option_help();

/// --warp triangles|smooth (default kDefaultWarpMode) and --no-texture, as
/// SynthesisOptions; UsageError naming the option for anything else.
SynthesisOptions synthesis_options(const ArgParser& parser);

/// "cpu" | "gl"; UsageError otherwise.
Backend parse_backend(const std::string& name);

/// Warps on the chosen backend. When GL is asked for but cannot be had (gl::GlUnavailable),
/// prints a warning naming the reason to stderr and uses the CPU warper (never a wrong
/// image); when GL is there but fails (gl::GlFailure: a broken shader, a GL error) the
/// error propagates, so the command exits 1 with the shader's file and log.
/// `used` (optional) receives the backend that actually ran.
Image warp_on(Backend backend, const Image& source, const std::vector<Vec2>& from,
              const std::vector<Vec2>& to, const std::vector<Triangle>& triangles,
              Backend* used = nullptr);

/// render_face on the chosen backend, with warp_on's fallback: the rig's mesh warped,
/// then the mouth layer composited over it.
Image render_on(Backend backend, const Image& photo, const FaceRig& rig, const SynthesizedFace& face,
                Backend* used = nullptr);

/// UsageError unless `path` ends in `extension` (".png", ".json"): the extension of an
/// output picks its format, so one we cannot write is refused before any work is done.
void require_extension(const std::string& path, const std::string& extension, const std::string& option);

/// UsageError unless `path` is a point file we can write (.json, .pts, .tem).
void require_point_extension(const std::string& path, const std::string& option);

}  // namespace mien::cli
