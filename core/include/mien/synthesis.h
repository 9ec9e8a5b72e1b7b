#pragma once
// One entry point for the whole synthesis path, shared by every front end (mien synth,
// sheet, batch, animate, the app's Mix and Teach views):
//
//   neutral FCPs + photo size --build_face_rig--> FaceRig        (once per face)
//   FaceRig + model + emotion --synthesize_face--> SynthesizedFace (once per frame)
//   photo + FaceRig + SynthesizedFace --render_face--> warped photo (CPU)
//
// A FaceRig holds what depends only on the neutral face: the warp mesh (the paper's
// 90-triangle mesh, or the dense mesh of the smooth warp) with its vertices at their
// neutral positions. A SynthesizedFace holds what one expression adds: the synthesized
// FCPs, the mesh's moved vertices and the triangles that fold over. Both are plain data
// in pixels, so the GL renderer draws the same triangles (app/gl) and tests can
// inspect every step.
//
// The mouth interior (what shows between lips that part further than in the photo), the
// eye interior (the eyeball under lids that open further) and the expression texture
// (the folds an expression makes in the skin) are RGBA layers in
// destination pixels, stacked into one (overlay_layer) and composited over the warped
// photo, so the CPU and the GPU paths draw the same layer.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mien/derived_points.h"
#include "mien/image.h"
#include "mien/mesh.h"
#include "mien/types.h"
#include "mien/warp.h"

namespace mien {

class ExpressionModel;

/// How the photo is deformed between the neutral and the synthesized FCPs.
enum class WarpMode {
  triangles,  ///< the paper's: one affine map per triangle of the FCP mesh
  smooth,     ///< a smooth displacement field over a dense mesh (no creases)
};

/// "triangles" | "smooth".
std::string_view warp_mode_name(WarpMode mode);
/// DataError listing the valid names for anything else.
WarpMode parse_warp_mode(std::string_view name);
/// The mode front ends start in: the smooth warp. The paper's triangle warp bends every
/// lip and brow line at the FCPs and creases the skin along its mesh edges: a sad + angry
/// mouth became a chevron, a raised upper lip a tent, and the chin showed the edges from
/// the mouth corners. The smooth field keeps those lines curved and the skin uncreased
/// (docs/figures/warp_triangles_vs_smooth.png), and the observers read it at least as
/// well (docs/evaluation.md section 7). The triangle warp stays one option away
/// (--warp triangles, Mix's radio button) and is what Teach shows: it is the paper's.
inline constexpr WarpMode kDefaultWarpMode = WarpMode::smooth;
/// The paper's mode, for the views that explain the paper (Teach) and the tests of it.
inline constexpr WarpMode kPaperWarpMode = WarpMode::triangles;

struct SynthesisOptions {
  WarpMode warp = kDefaultWarpMode;
  /// Draw a mouth interior where the lips part further than in the neutral photo.
  bool mouth_interior = true;
  /// Draw the expression's folds and wrinkles (expression_texture.h) over the warp.
  bool expression_texture = true;
  /// Draw the eyeball unstretched where the lids open wider than in the neutral photo.
  bool eye_interior = true;
};

struct SmoothWarpRig;  // smooth_warp.h: the smooth mode's precomputed field

/// What depends only on the neutral face: built once per face (and per option change).
struct FaceRig {
  Shape neutral;           ///< the neutral FCPs, pixels: mesh_landmarks of the given ones
  int width = 0;           ///< photo size, pixels
  int height = 0;
  SynthesisOptions options;
  Mesh mesh;               ///< the warp mesh, vertices at their neutral positions
  /// The chin, jaw, cheeks, nose and nasolabial points (derived_points.h) placed on the
  /// neutral face: vertices of the triangle mode's mesh (right after the FCPs) and
  /// centres of the smooth mode's field, moved by the FCPs in both. Empty for a shape
  /// that is not FCP30.
  std::vector<DerivedPoint> derived;
  Vec2 down{0.0, 1.0};     ///< the neutral face's down direction (unit, pixels)
  /// The paper's mesh over the FCPs alone (build_face_mesh on `neutral`, 90 triangles
  /// for FCP30): what the smooth mode's synthesize_face keeps from folding (fold_limit.h).
  Mesh fcp_mesh;
  /// Smooth mode only: the field that moves the dense mesh with the FCPs.
  std::shared_ptr<const SmoothWarpRig> smooth;
};

/// The rig for a neutral face in a photo of `width` x `height` pixels. DataError (naming
/// the problem) for a face build_face_mesh refuses (no points, non-finite coordinates).
FaceRig build_face_rig(const Shape& neutral, int width, int height, const SynthesisOptions& options = {});

/// One synthesized expression on a rig.
struct SynthesizedFace {
  Shape points;                 ///< the synthesized FCPs, pixels
  std::vector<Vec2> derived;    ///< rig.derived moved with them (move_derived_points), pixels
  std::vector<Vec2> moved;      ///< rig.mesh.vertices after the expression, pixels
  std::vector<int> foldovers;   ///< indices into rig.mesh.triangles that fold over
  double largest_move_px = 0;   ///< largest FCP move from the neutral, pixels
};

/// The model's expression for `emotion` on the rig's face (eqs. 5-8, then the mesh),
/// its FCPs limited so that no triangle of its mesh folds (limit_folds; the smooth mode:
/// rig.fcp_mesh, then the dense mesh, by scaling the mouth's or the face's motion).
SynthesizedFace synthesize_face(const FaceRig& rig, const ExpressionModel& model, const EmotionVector& emotion);

/// The same for FCPs given directly (pixels, the rig's schema order), e.g. a real
/// expressive annotation or an edited shape. DataError when the count differs.
SynthesizedFace deform_face(const FaceRig& rig, const Shape& points);

/// An RGBA image placed at (x, y) in destination pixels, composited "over" (straight
/// alpha) by composite_layer and by the GL renderer alike.
struct ImageLayer {
  Image rgba;  ///< 4 channels; empty when there is nothing to draw
  int x = 0;
  int y = 0;
  bool empty() const { return rgba.width == 0 || rgba.height == 0; }
};

/// The mouth interior to draw over the warped photo for this expression: empty when
/// the rig's options disable it or the lips part no further than in the photo.
ImageLayer mouth_interior_layer(const Image& neutral_photo, const FaceRig& rig, const SynthesizedFace& face);

/// The eyeball to draw over the warped photo where an eye opens wider than in the
/// photo (eye_interior.h): empty when the rig's options disable it or no eye widens.
ImageLayer eye_interior_layer(const Image& neutral_photo, const FaceRig& rig, const SynthesizedFace& face);

/// The folds and wrinkles of this expression (expression_texture.h), shaped by the
/// neutral photo's skin: empty when the rig's options disable them or the face is at its
/// neutral.
ImageLayer expression_texture_layer(const Image& neutral_photo, const FaceRig& rig, const SynthesizedFace& face);

/// `above` over `below` as one layer (straight alpha, over the union of both boxes);
/// either one when the other is empty.
ImageLayer stack_layers(const ImageLayer& below, const ImageLayer& above);

/// Everything drawn over the warped photo, as the one layer every front end (CPU and
/// GL) composites: the expression texture, the eye interior over it, the mouth interior
/// over both.
ImageLayer overlay_layer(const Image& neutral_photo, const FaceRig& rig, const SynthesizedFace& face);

/// destination = layer over destination, per channel
/// round(src * a / 255) + round(dst * (255 - a) / 255): what GL's blending (llvmpipe's,
/// measured by tests/gl/test_gl_mouth.cpp) gives an 8-bit target.
/// The destination keeps its channel count (1 to 4); pixels outside it are skipped.
void composite_layer(Image& destination, const ImageLayer& layer);

/// The whole CPU rendering: the photo warped by the rig's mesh, then overlay_layer.
Image render_face(const Image& neutral_photo, const FaceRig& rig, const SynthesizedFace& face,
                  const WarpOptions& options = {});

}  // namespace mien
