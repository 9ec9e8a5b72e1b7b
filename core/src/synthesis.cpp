#include "mien/synthesis.h"

#include <algorithm>
#include <cmath>

#include "mien/brow_floor.h"
#include "mien/brow_limit.h"
#include "mien/error.h"
#include "mien/expression_texture.h"
#include "mien/eye_interior.h"
#include "mien/fold_limit.h"
#include "mien/jaw_limit.h"
#include "mien/lid_limit.h"
#include "mien/model.h"
#include "mien/mouth_interior.h"
#include "mien/schema.h"
#include "mien/smooth_warp.h"

namespace mien {

std::string_view warp_mode_name(WarpMode mode) {
  switch (mode) {
    case WarpMode::triangles: return "triangles";
    case WarpMode::smooth: return "smooth";
  }
  return "triangles";
}

WarpMode parse_warp_mode(std::string_view name) {
  if (name == "triangles") return WarpMode::triangles;
  if (name == "smooth") return WarpMode::smooth;
  throw UsageError("warp mode '" + std::string(name) + "': expected triangles or smooth");
}

FaceRig build_face_rig(const Shape& neutral, int width, int height, const SynthesisOptions& options) {
  FaceRig rig;
  rig.neutral = mesh_landmarks(neutral);  // touching inner lips as one point
  rig.width = width;
  rig.height = height;
  rig.options = options;
  rig.fcp_mesh = build_face_mesh(rig.neutral, width, height);
  rig.derived = place_derived_points(rig.neutral);
  if (!rig.derived.empty()) rig.down = derived_down_direction(rig.neutral);
  switch (options.warp) {
    case WarpMode::triangles: {
      std::vector<Vec2> at;
      for (const DerivedPoint& p : rig.derived) at.push_back(p.neutral);
      rig.mesh = build_face_mesh(rig.neutral, at, width, height);
      break;
    }
    case WarpMode::smooth:
      rig.smooth = std::make_shared<const SmoothWarpRig>(build_smooth_warp(rig.neutral, width, height, rig.mesh));
      break;
  }
  return rig;
}

SynthesizedFace deform_face(const FaceRig& rig, const Shape& points) {
  if (points.size() != rig.neutral.size())
    throw DataError("deform face: " + std::to_string(points.size()) + " points given for a face of " +
                    std::to_string(rig.neutral.size()));
  SynthesizedFace face;
  face.points = points;
  face.derived = move_derived_points(rig.derived, rig.neutral, points, rig.down);
  if (rig.smooth) {
    const std::vector<Vec2> centre_moves = centre_displacements(*rig.smooth, rig.neutral, points);
    face.moved = smooth_moved_vertices(*rig.smooth, rig.mesh.vertices, centre_moves);
    face.foldovers = smooth_foldovers(*rig.smooth, rig.mesh, face.moved);
  } else {
    face.moved = moved_vertices(rig.mesh, points, face.derived);
    face.foldovers = find_foldovers(rig.mesh.triangles, rig.mesh.vertices, face.moved);
  }
  for (std::size_t i = 0; i < points.size(); ++i)
    face.largest_move_px = std::max(face.largest_move_px, glm::distance(points[i], rig.neutral[i]));
  return face;
}

SynthesizedFace synthesize_face(const FaceRig& rig, const ExpressionModel& model, const EmotionVector& emotion) {
  // A squint narrows the eye but never shuts it (lid_limit.h); mixed frowns draw the
  // brows together but never into one (brow_limit.h); mixed jaw drops open the mouth
  // less than their sum, never past what a jaw opens (jaw_limit.h); lowered brows come
  // down onto the lids, never through them (brow_floor.h).
  const Shape& n = rig.neutral;
  const Shape points = limit_jaw_drop(
      n, limit_brow_gap(n, limit_brow_descent(n, limit_lid_closure(n, model.synthesize(n, emotion)))));
  // Lips that would pass through each other on this face are held where they touch.
  // The triangle mode keeps its own mesh (the FCPs and the derived points) from folding;
  // the smooth mode the paper's mesh over the FCPs (its dense mesh follows a smooth field).
  if (rig.mesh.derived_count > 0)
    return deform_face(rig, limit_folds(rig.mesh, rig.neutral, points, rig.derived, rig.down));
  const Shape limited = limit_folds(rig.fcp_mesh, rig.neutral, points);
  SynthesizedFace face = deform_face(rig, limited);
  if (!rig.smooth || face.foldovers.empty()) return face;
  // The smooth field can still fold its dense mesh where the paper's mesh does not (two
  // emotions pressing and pulling the lips at once: sad + angry on 5 of 69 London faces
  // before this). Hold the mouth's motion back as little as needed, by bisection as the
  // fold limiter does (continuous in the model's shape), or the whole face's when the
  // mouth alone cannot keep it.
  const Schema& schema = Schema::fcp30();
  std::vector<int> group = schema.group("mouth");
  const auto scaled = [&](double t) {
    Shape p = limited;
    for (int i : group) {
      const auto k = static_cast<std::size_t>(i);
      p[k] = rig.neutral[k] + t * (limited[k] - rig.neutral[k]);
    }
    return p;
  };
  if (limited.size() != schema.size() || !deform_face(rig, scaled(0.0)).foldovers.empty()) {
    group.resize(limited.size());
    for (std::size_t i = 0; i < group.size(); ++i) group[i] = static_cast<int>(i);
  }
  double lo = 0.0, hi = 1.0;
  SynthesizedFace best = deform_face(rig, scaled(0.0));
  while (hi - lo > 1e-3) {
    const double mid = 0.5 * (lo + hi);
    SynthesizedFace f = deform_face(rig, scaled(mid));
    if (f.foldovers.empty()) {
      lo = mid;
      best = std::move(f);
    } else {
      hi = mid;
    }
  }
  return best;
}

ImageLayer mouth_interior_layer(const Image& neutral_photo, const FaceRig& rig, const SynthesizedFace& face) {
  if (!rig.options.mouth_interior) return {};
  return draw_mouth_interior(neutral_photo, rig, face.points);
}

ImageLayer eye_interior_layer(const Image& neutral_photo, const FaceRig& rig, const SynthesizedFace& face) {
  if (!rig.options.eye_interior) return {};
  return draw_eye_interior(neutral_photo, rig, face);
}

ImageLayer expression_texture_layer(const Image& neutral_photo, const FaceRig& rig, const SynthesizedFace& face) {
  if (!rig.options.expression_texture) return {};
  return draw_expression_texture(neutral_photo, rig, face);
}

ImageLayer stack_layers(const ImageLayer& below, const ImageLayer& above) {
  if (above.empty()) return below;
  if (below.empty()) return above;
  const int x0 = std::min(below.x, above.x), y0 = std::min(below.y, above.y);
  const int x1 = std::max(below.x + below.rgba.width, above.x + above.rgba.width);
  const int y1 = std::max(below.y + below.rgba.height, above.y + above.rgba.height);
  ImageLayer out{Image(x1 - x0, y1 - y0, 4, 0), x0, y0};
  const auto pixel = [](const ImageLayer& l, int x, int y, int c) -> int {
    const int lx = x - l.x, ly = y - l.y;
    if (lx < 0 || ly < 0 || lx >= l.rgba.width || ly >= l.rgba.height) return 0;
    return l.rgba.at(lx, ly, c);
  };
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const int ab = pixel(below, x, y, 3), aa = pixel(above, x, y, 3);
      if (ab == 0 && aa == 0) continue;
      // Straight-alpha "over": a = aa + ab (1 - aa), c = (ca aa + cb ab (1 - aa)) / a.
      const double fa = aa / 255.0, fb = ab / 255.0 * (1.0 - aa / 255.0);
      const double a = fa + fb;
      for (int c = 0; c < 3; ++c)
        out.rgba.at(x - x0, y - y0, c) = static_cast<std::uint8_t>(
            std::lround((pixel(above, x, y, c) * fa + pixel(below, x, y, c) * fb) / a));
      out.rgba.at(x - x0, y - y0, 3) = static_cast<std::uint8_t>(std::lround(a * 255.0));
    }
  return out;
}

ImageLayer overlay_layer(const Image& neutral_photo, const FaceRig& rig, const SynthesizedFace& face) {
  // The eyeball is seen through the lids' opening as the mouth's interior is through the
  // lips': both go over the skin's folds and shading, which belong outside the openings
  // (a fold's soft edge reaching into the aperture would otherwise grey the new white).
  // The two openings never overlap, so their order between them does not matter.
  const ImageLayer skin = expression_texture_layer(neutral_photo, rig, face);
  return stack_layers(stack_layers(skin, eye_interior_layer(neutral_photo, rig, face)),
                      mouth_interior_layer(neutral_photo, rig, face));
}

namespace {

/// x * y / 255 rounded to nearest, exactly (x, y in 0..255).
int mul_255(int x, int y) {
  const int t = x * y + 128;
  return (t + (t >> 8)) >> 8;
}

/// src over dst with alpha a, as llvmpipe blends an 8-bit target: each product rounded
/// on its own (src * a / 255 and dst * (255 - a) / 255), then added. One rounding of the
/// sum instead differs from it by a level on about one feathered pixel in five.
std::uint8_t blend_over(int src, int dst, int a) {
  return static_cast<std::uint8_t>(std::min(255, mul_255(src, a) + mul_255(dst, 255 - a)));
}

}  // namespace

void composite_layer(Image& destination, const ImageLayer& layer) {
  if (layer.empty()) return;
  const int channels = destination.channels;
  const int colour = std::min(channels, 3);
  for (int y = 0; y < layer.rgba.height; ++y) {
    const int dy = layer.y + y;
    if (dy < 0 || dy >= destination.height) continue;
    for (int x = 0; x < layer.rgba.width; ++x) {
      const int dx = layer.x + x;
      if (dx < 0 || dx >= destination.width) continue;
      const int a = layer.rgba.at(x, y, 3);
      if (a == 0) continue;
      if (channels == 1 || channels == 2) {
        // Grey destination: the layer's luma (Rec. 601 weights, as a grey photo would have).
        const int luma = static_cast<int>(std::lround(0.299 * layer.rgba.at(x, y, 0) + 0.587 * layer.rgba.at(x, y, 1) +
                                                      0.114 * layer.rgba.at(x, y, 2)));
        const int d = destination.at(dx, dy, 0);
        destination.at(dx, dy, 0) = blend_over(luma, d, a);
        continue;
      }
      for (int c = 0; c < colour; ++c) {
        const int s = layer.rgba.at(x, y, c);
        const int d = destination.at(dx, dy, c);
        destination.at(dx, dy, c) = blend_over(s, d, a);
      }
    }
  }
}

Image render_face(const Image& neutral_photo, const FaceRig& rig, const SynthesizedFace& face,
                  const WarpOptions& options) {
  Image out = warp_image(neutral_photo, rig.mesh.vertices, face.moved, rig.mesh.triangles, options);
  composite_layer(out, overlay_layer(neutral_photo, rig, face));
  return out;
}

}  // namespace mien
