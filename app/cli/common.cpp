#include "cli/common.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cli/args.h"
#include "gl/headless_warp.h"
#include "mien/annotation.h"
#include "mien/batch_manifest.h"
#include "mien/error.h"
#include "mien/face_frame.h"
#include "mien/paths.h"
#include "mien/warp.h"

namespace mien::cli {

std::string warp_option_help() {
  return "triangles: the paper's warp, one affine map per triangle of a Delaunay mesh over the FCPs, the derived "
         "chin, cheek and nose points and the border (122 triangles on an FCP30 face); smooth: a thin-plate spline "
         "field on a dense mesh, no creases "
         "(default: " + std::string(warp_mode_name(kDefaultWarpMode)) + ")";
}

std::string texture_option_help() {
  return "leave out the expression texture (the folds and wrinkles drawn over the warp: frown and forehead "
         "lines, nose wrinkles, nasolabial folds, crow's feet); the warp and the mouth interior only";
}

SynthesisOptions synthesis_options(const ArgParser& parser) {
  SynthesisOptions options;
  try {
    options.warp = parse_warp_mode(parser.value_or("warp", std::string(warp_mode_name(kDefaultWarpMode))));
  } catch (const UsageError& e) {
    throw UsageError(std::string("--warp: ") + e.what());
  }
  options.expression_texture = !parser.has("no-texture");
  return options;
}

Backend parse_backend(const std::string& name) {
  if (name == "cpu") return Backend::cpu;
  if (name == "gl") return Backend::gl;
  throw UsageError("--backend: expected 'cpu' or 'gl', got '" + name + "'");
}

namespace {

/// The warp (and, when given, the layer over it) on the chosen backend, with the
/// GL-to-CPU fallback of warp_on.
Image warp_with_layer(Backend backend, const Image& source, const std::vector<Vec2>& from,
                      const std::vector<Vec2>& to, const std::vector<Triangle>& triangles,
                      const ImageLayer& layer, Backend* used) {
  if (backend == Backend::gl) {
    try {
      Image out = gl::warp_image_headless(source, from, to, triangles, layer);
      if (used) *used = Backend::gl;
      return out;
    } catch (const gl::GlUnavailable& e) {
      std::fprintf(stderr, "mien: warning: GL backend unavailable, using the CPU warper: %s\n", e.what());
    }
  }
  if (used) *used = Backend::cpu;
  Image out = warp_image(source, from, to, triangles);
  composite_layer(out, layer);
  return out;
}

}  // namespace

Image warp_on(Backend backend, const Image& source, const std::vector<Vec2>& from,
              const std::vector<Vec2>& to, const std::vector<Triangle>& triangles, Backend* used) {
  return warp_with_layer(backend, source, from, to, triangles, ImageLayer{}, used);
}

Image render_on(Backend backend, const Image& photo, const FaceRig& rig, const SynthesizedFace& face,
                Backend* used) {
  return warp_with_layer(backend, photo, rig.mesh.vertices, face.moved, rig.mesh.triangles,
                         overlay_layer(photo, rig, face), used);
}

FaceFiles face_files(const ArgParser& parser) {
  const bool automatic = parser.value_or("fcp", "") == "auto";
  if (parser.has("face-index") && parser.has("fcp") && !automatic)
    throw UsageError("--face-index picks one of the faces found automatically: leave it out when --fcp is given");
  if (parser.has("face") && (automatic || !parser.has("fcp"))) {
    const std::string photo = *parser.value("face");
    if (!automatic && !parser.has("face-index"))
      if (const auto saved = annotation_beside(photo)) return {photo, saved->string(), true};
    return {photo, {}};
  }
  if (automatic) throw UsageError("--fcp auto places the FCPs on a photo: give it with --face");
  return {parser.value_or("face", asset_path(kDefaultFace).string()),
          parser.value_or("fcp", asset_path(kDefaultFacePoints).string())};
}

std::string fcp_option_help(const std::string& formats) {
  return "its FCPs: " + formats + " (default: the bundled annotation; with --face alone, the annotation saved "
         "beside the photo, <stem>.fcp.json, .json, .pts or .tem, else placed by dlib; 'auto': placed by dlib)";
}

void add_face_index_option(ArgParser& parser) {
  parser.option("face-index", "K",
                "with --face and no --fcp, when the photo holds several faces: place the FCPs on face K "
                "(0 = the largest, by decreasing size)");
}

void require_extension(const std::string& path, const std::string& extension, const std::string& option) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext != extension)
    throw UsageError(option + " " + path + ": expected a " + extension + " file (the extension picks the format)");
}

void require_point_extension(const std::string& path, const std::string& option) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext != ".json" && ext != ".pts" && ext != ".tem")
    throw UsageError(option + " " + path + ": unknown point format '" + ext + "' (use .json, .pts or .tem)");
}

NeutralFace load_neutral_face(const ArgParser& parser, int channels) {
  NeutralFace face;
  face.files = face_files(parser);
  face.image = load_image(face.files.image, channels);
  if (face.files.points.empty()) {
    face.placed = place_fcps(face.image, face.files.image, face_index_option(parser));
    face.points = face.placed->fcp30;
    std::fprintf(stderr, "mien %s: %s\n", parser.command().c_str(),
                 describe_placement(*face.placed, face.files.image).c_str());
    check_points_fit(face.points, face.image, face.files.image);
    check_distinct_points(face.points, face.files.image);
  } else {
    if (face.files.beside)
      std::fprintf(stderr, "mien %s: the FCPs of %s (beside the photo; --fcp auto places them by dlib instead)\n",
                   parser.command().c_str(), face.files.points.c_str());
    face.points = read_fcp30(face.files.points);
    check_points_fit(face.points, face.image, face.files.points);
    check_distinct_points(face.points, face.files.points);
    // The face frame needs two distinct eye corners: the annotation's fault otherwise.
    try {
      (void)FaceFrame::of(face.points);
    } catch (const DataError& e) {
      throw FileError(face.files.points, e.what());
    }
  }
  return face;
}

}  // namespace mien::cli
