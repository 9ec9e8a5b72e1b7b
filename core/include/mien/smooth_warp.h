#pragma once
// The smooth warp (issue 9): a thin-plate spline (Arad & Reisfeld's RBF warping, which
// the paper cites) interpolates the FCP displacements, and a dense mesh (a few pixels
// between vertices) samples it, so the warp is drawn with the same textured triangles
// on the CPU (warp_triangles) and the GPU (WarpRenderer) but no crease follows a
// triangle edge of the paper's 90-triangle mesh.
//
// What the field is, in the face frame of the neutral FCPs (units of base, so a face's
// field does not depend on its size or tilt):
//
//   displacement(p) = window(p) * ( S(p) + H(p) * opening )
//
//  - S is an ordinary (Euclidean) thin-plate spline through centres: the 30 FCPs;
//    derived points along each eyelid (on the quadratic through the lid's corners and
//    centre, moving with the same quadratic blend of their displacements), so each lid
//    follows its own points; the derived points of derived_points.h (chin and jaw,
//    which take a share of the lower lip's drop, so a jaw that drops carries the chin;
//    the nasolabial region, the nose wings and base, the cheeks), moved by the same rule
//    as in the triangle mode; and zero-move anchors on the support ellipse. S is smooth
//    everywhere;
//  - the mouth slit is a CUT: a curve (the quadratic through the inner lip corners and
//    the lower inner lip, or the middle of the inner lips when the mouth is closed)
//    across which the field jumps. H is the double-layer potential of the slit with a
//    density that is 1 at the inner lip centre and falls quadratically to 0 at the
//    corners: harmonic (so smooth, no crease) everywhere off the slit, +1/2 of the
//    density just above it and -1/2 just below, continuous round the corners, decaying
//    like a dipole away from the mouth. `opening` is how much the inner lips' gap
//    changed (lip.inner.upper's move minus lip.inner.lower's). So across the slit the
//    upper lip and the lower lip part (or close) by exactly the inner lips' change,
//    while S carries what both lips share; S is fitted to each centre's move minus
//    its H * opening, so the field still passes through every centre. (A TPS whose
//    distances go round the slit was tried first: it is not positive definite and
//    oscillated by tens of pixels along the slit.)
//  - the dense mesh is cut along the slit: its vertices there are doubled, the upper
//    copy takes H's value from above and the lower copy from below, and a strip of
//    triangles, flat in the neutral face, fills the gap as the lips part (like the
//    triangle mode's lip triangles; the mouth interior layer covers it). An opened
//    mouth's interior above the lower inner lip belongs to the upper side, so visible
//    teeth move with the upper lip;
//  - the eyes are open in a neutral photo, so their aperture is content, not a slit:
//    each lid follows its own derived points and the aperture between them is
//    interpolated (a cut would tear a hole with nothing to show in it);
//  - support: the window is 1 on an ellipse through the corners of the centres'
//    bounding box and falls smoothly (C2) to 0 on that ellipse grown 1.3 times (where
//    the anchors sit), and to 0 at the image border. Vertices outside the support never
//    move; triangles all of whose vertices never move are not in the mesh at all (the
//    warpers start from a copy of the photo, so those pixels are the photo's own).
//
// Speed: everything that depends only on the neutral face is done once, in
// build_smooth_warp: the slit potential, the LU of the TPS system, and the product of
// the kernel rows of every dense vertex with its inverse, so that per frame a vertex's
// displacement is one row of a (vertices x centres) float matrix times the centres'
// displacements (smooth_moved_vertices).

#include <cstdint>
#include <vector>

#include "mien/derived_points.h"
#include "mien/mesh.h"
#include "mien/types.h"

namespace mien {

/// Which side of the mouth slit a point takes its field from.
enum class SlitSide : std::uint8_t {
  none,   ///< decided by where the point is (every point off the slit)
  upper,  ///< the upper lip's: on or near the slit, H is taken from above it
  lower,  ///< the lower lip's: from below
};

/// One derived term of a centre's displacement: weight * displacement of FCP `point`.
struct CentreTerm {
  int point = 0;
  double weight = 0.0;
};

/// A centre of the field: where it is on the neutral face and how it moves.
struct FieldCentre {
  Vec2 neutral;                  ///< pixels
  SlitSide side = SlitSide::none;
  std::vector<CentreTerm> terms; ///< displacement = sum of weight * FCP displacement
  /// A derived point (index into SmoothWarpRig::derived): its displacement is
  /// derived_motion's instead of `terms`. -1 for every other centre.
  int derived = -1;
  /// "fcp", "lid", "anchor", or a derived point's kind ("chin", "jaw", "cheek", "nose",
  /// "nasolabial"); for tests and diagnostics.
  const char* what = "";
};

/// A quadratic curve in the neutral face frame: y = a + b x + c x^2 for x in
/// (x_left, x_right) (normalized units, y up): the slit and the upper inner lip line.
struct SlitCurve {
  double x_left = 0.0, x_right = 0.0;
  double a = 0.0, b = 0.0, c = 0.0;
  double y(double x) const { return a + (b + c * x) * x; }
};

struct SmoothWarpRig {
  double spacing_px = 0.0;        ///< distance between neighbouring dense vertices
  Vec2 frame_origin{0.0, 0.0};    ///< the neutral face frame (pixels; see face_frame.h)
  double frame_base = 1.0;
  double frame_theta = 0.0;
  Vec2 down{0.0, 1.0};            ///< the face's down direction, unit vector in pixels
  int width = 0, height = 0;      ///< image size, pixels

  std::vector<FieldCentre> centres;
  std::vector<DerivedPoint> derived;  ///< place_derived_points of the neutral FCPs
  /// The FCPs whose moves make the opening (lip.inner.upper minus lip.inner.lower).
  int opening_upper = -1, opening_lower = -1;

  SlitCurve slit;                 ///< the cut, as a curve
  SlitCurve upper_inner_lip;      ///< the quadratic through the inner lip corners and lip.inner.upper
  /// The cut as the mesh has it: points on `slit` (normalized) from the left inner lip
  /// corner to the right one, and the density of H at each (0 at the corners).
  std::vector<Vec2> slit_line;
  std::vector<double> slit_density;

  /// Support window: ellipse centre and semi-axes (normalized units), and its growth.
  Vec2 window_centre{0.0, 0.0};
  Vec2 window_axes{1.0, 1.0};
  double window_growth = 1.3;
  double border_margin_px = 1.0;  ///< the field falls to 0 over this distance from the image border

  /// S's centres (normalized): the field centres, those within 0.01 base of one another
  /// merged (a closed mouth's inner lips), with which S centre each field centre went
  /// to and the mean H of each S centre's members.
  std::vector<Vec2> spline_points;
  std::vector<int> centre_spline;
  std::vector<int> spline_members;
  std::vector<double> spline_opening;
  /// S's system inverse, (spline points + 3)^2, column-major.
  std::vector<double> inverse;

  /// Per dense vertex (rig mesh order): -1 = never moves, else its row in `vertex_weights`.
  std::vector<int> vertex_row;
  /// rows x (centres + 1), row-major: a moving vertex's displacement = row . moves, where
  /// moves = the centres' displacements, then the opening (centre_displacements).
  std::vector<float> vertex_weights;
  std::vector<SlitSide> vertex_side; ///< per dense vertex: the side its field is taken from

  /// The slit in the mesh: vertex indices of the cut from the left inner lip corner to
  /// the right one, upper copies and lower copies (the corners are shared).
  std::vector<int> slit_upper, slit_lower;
  /// Triangles of the strip between the copies: flat in the neutral face, oriented so
  /// that their signed area is positive while the upper lip stays above the lower one.
  std::vector<int> strip_triangles;
  /// The upper inner lip line, neutral pixels, at the slit's points' x (corners
  /// included): with the lower copies of the slit it bounds the mouth opening.
  std::vector<Vec2> upper_lip_line;
  std::vector<float> upper_lip_weights;  ///< its rows, like vertex_weights
};

/// The dense mesh's default vertex spacing in pixels for a face whose frame base is
/// `base_px`: base/8, but at least min(8 px, base/5) and at most 12 px.
double default_dense_spacing(double base_px);

/// Builds the smooth warp for a neutral FCP30 face in a width x height photo: fills
/// `mesh` (dense vertices at their neutral positions, landmark_count 0) and returns the
/// field. DataError (naming the problem) for a shape that is not FCP30, a degenerate
/// face frame, inner lip corners not left and right of each other, or a singular
/// system. `spacing_px` <= 0 picks default_dense_spacing(the face frame's base).
SmoothWarpRig build_smooth_warp(const Shape& neutral, int width, int height, Mesh& mesh,
                                double spacing_px = 0.0);

/// The centres' displacements (pixels) for the FCPs moved from `neutral` to `points`,
/// then the opening (one more entry): what vertex_weights' rows multiply.
std::vector<Vec2> centre_displacements(const SmoothWarpRig& rig, const Shape& neutral, const Shape& points);

/// The dense mesh's moved vertices: `vertices` (the rig mesh's) plus the field.
std::vector<Vec2> smooth_moved_vertices(const SmoothWarpRig& rig, const std::vector<Vec2>& vertices,
                                        const std::vector<Vec2>& centre_moves);

/// The field itself at any point (pixels in, displacement in pixels out), evaluated from
/// the TPS directly (not from the dense mesh): for tests and diagnostics. `side`
/// matters for points on the slit.
Vec2 smooth_field_at(const SmoothWarpRig& rig, Vec2 point, SlitSide side, const std::vector<Vec2>& centre_moves);

/// Fold-overs of the dense mesh: find_foldovers, plus strip triangles whose lips crossed
/// (the lower lip's copy above the upper one's).
std::vector<int> smooth_foldovers(const SmoothWarpRig& rig, const Mesh& mesh, const std::vector<Vec2>& moved);

/// The inner lip lines as this warp draws them, for the FCPs moved from `neutral` to
/// `points`: `upper` = the upper inner lip line (the quadratic through the inner lip
/// corners and lip.inner.upper) carried by the upper side's field, `lower` = the slit's
/// lower copies as the mesh moves them (to float rounding, 1e-4 px); both from lip.inner.L to lip.inner.R,
/// one point per slit vertex, the ends shared. mouth_interior.h's inner_lip_opening
/// returns these for a smooth rig, so the mouth layer meets the warped lips exactly.
void smooth_lip_lines(const SmoothWarpRig& rig, const Shape& neutral, const Shape& points, std::vector<Vec2>& upper,
                      std::vector<Vec2>& lower);

}  // namespace mien
