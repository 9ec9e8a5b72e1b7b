#pragma once
// Derived mesh points: the chin and jaw, the cheeks, the nose wings and the nasolabial
// region, which the 30 FCPs do not reach (issue 8: "the mesh may gain derived points
// placed from the face frame and moved by the prototypes; the 30 clicked FCPs stay the
// user's schema").
//
// Without them the face below and beside the mouth is a few large triangles between the
// FCPs and the fixed ring: a jaw that drops stretches the lip skin to the ring instead of
// carrying the chin down, a smile's raised corners drag a long strip of cheek but the
// cheek itself does not rise, and a raised upper lip pulls one triangle up to a point
// under the nose.
//
// Design: every derived point is
//  - PLACED on the neutral face from one FCP and an offset in the face frame (units of
//    base, y up; face_frame.h): the mean offset, over the 69 London neutral faces, of the
//    landmark of the Face Research Lab's 189-point template (data/london/tem) that marks
//    the spot from that FCP's dlib position (numbers in derived_points.cpp);
//  - MOVED by a fixed rule of the FCP displacements: a sum of shares of one FCP's motion,
//    either all of it or only its upward or downward part along the face's vertical
//    (e.g. the chin takes 0.95 of the lower lip's drop: a jaw that opens carries it),
//    or only the part of its rise beyond another FCP's rise (the nose rises with the
//    upper lip only where the lip rises more than the mouth corners: AU10, not a smile).
// The rule is positively homogeneous (scaling every FCP motion by s >= 0 scales every
// derived motion by s) and zero at the neutral face, so the fold limiter's scaling
// carries over and all sliders at zero still warp nothing. It is not a model output:
// it follows whatever moves the FCPs (any trained model, a user's own, an edited or a
// real expressive annotation, the rbn1/rbn2/additive kinds alike) without retraining,
// and a training set stays the 30 clicked points. The price: a motion the FCPs do not
// show (a cheek raised with the mouth corners still) cannot be asked for; the derived
// points only spread the FCPs' motion over the skin the way the muscles do.
//
// Both warp modes use the same points: the triangle mode adds them to its mesh
// (FaceRig::mesh, between the FCPs and the anchors), the smooth mode makes them centres
// of its field (smooth_warp.h). The GL renderer draws the rig's mesh, so it needs nothing
// of its own.

#include <string>
#include <vector>

#include "mien/schema.h"
#include "mien/types.h"

namespace mien {

/// Which part of an FCP's motion a derived point takes a share of.
enum class MotionPart {
  all,   ///< the whole displacement vector
  down,  ///< only its component along the face's down direction, when positive
  up,    ///< only its component along the face's up direction, when positive
  /// only the part of its upward component beyond the upward component of another FCP's
  /// motion (DerivedTerm::ref), when positive: an upper lip raised above what the mouth
  /// corners' own rise carries (AU10, not AU12's smile)
  up_beyond,
};

/// One term of a derived point's motion: share * part(displacement of FCP `fcp`).
struct DerivedTerm {
  int fcp = 0;
  double share = 0.0;
  MotionPart part = MotionPart::all;
  int ref = -1;  ///< MotionPart::up_beyond's reference FCP
};

struct DerivedPoint {
  std::string name;    ///< e.g. "chin", "jaw.L", "cheek.R" (sides by image side, as the schema)
  const char* kind;    ///< "chin", "jaw", "cheek", "nose", "nasolabial"
  Vec2 neutral;        ///< pixels, on the neutral face
  std::vector<DerivedTerm> terms;
};

/// The derived points of a neutral FCP30 face (pixels), in a fixed order: chin, then per
/// side (L, R) chin side, jaw, nasolabial lower and upper, nose wing, cheek inner and
/// outer, then the nose base. Empty for a shape that is not FCP30 (mien warp's point
/// sets). DataError for a degenerate face frame.
std::vector<DerivedPoint> place_derived_points(const Shape& neutral, const Schema& schema = Schema::fcp30());

/// Where the derived points are when the FCPs moved from `neutral` to `points` (pixels).
/// `down` is the neutral face's down direction, a unit vector in pixels
/// (derived_down_direction). Exactly the neutral positions when points == neutral.
std::vector<Vec2> move_derived_points(const std::vector<DerivedPoint>& derived, const Shape& neutral,
                                      const Shape& points, Vec2 down);

/// The motion (pixels) of one derived point for FCP motions `moves` (pixels, one per FCP).
Vec2 derived_motion(const DerivedPoint& point, const std::vector<Vec2>& moves, Vec2 down);

/// The face's down direction (pixels, unit) of a neutral FCP30 face: perpendicular to the
/// inner eye corners' line, towards the chin.
Vec2 derived_down_direction(const Shape& neutral, const Schema& schema = Schema::fcp30());

}  // namespace mien
