#pragma once
// The mouth interior: what shows between lips that part further than in the
// neutral photo. Without it the warp fills the new gap by stretching the few rows of
// lip skin on the inner lip line into a pink band.
//
// The layer is RGBA in destination pixels over the synthesized opening's bounding box
// (synthesis.h ImageLayer, composited "over" by composite_layer and by the GL renderer
// alike). Its alpha covers the synthesized opening between the inner lips with a 1 px
// feathered edge. Inside, per pixel:
//  - when the photo already shows teeth (an opening of some height, brighter than the
//    skin, e.g. the bundled astronaut's), the photo moved with the upper lip: the source
//    point is the pixel minus the upper inner lip's displacement at that place along
//    the mouth, used where it falls inside the neutral opening. Visible teeth hang from
//    the upper jaw, so they keep their proportions instead of being stretched;
//  - everywhere else a procedural interior in the mouth's own frame (along the lip
//    line, and from the upper to the lower inner lip): a dark cavity in the lips' own
//    colour strongly darkened, darkest at the back and centre; upper teeth hanging
//    from the upper lip (only when the photo shows no interior of its own), shorter
//    and darker toward the corners (the arch turning away, the buccal corridor), with
//    faint gaps between teeth placed on a circular arch; lower teeth and a tongue
//    hint where the jaw opens wide.
// Tones come from the photo: the lips' mean colour (between the outer and inner lip
// lines) and the cheeks' median colour, which sets the teeth's brightness and tint.
// Deterministic, no allocation beyond the layer and a few small tables.

#include <array>
#include <vector>

#include "mien/image.h"
#include "mien/synthesis.h"
#include "mien/types.h"

namespace mien {

/// The opening between the inner lips, as the warp draws the lips' inner edges.
/// Both chains run from the left end of the inner lip line (lip.inner.L) to its right
/// end (lip.inner.R) and share those two points.
struct LipOpening {
  std::vector<Vec2> upper;  ///< inner edge of the upper lip, pixels
  std::vector<Vec2> lower;  ///< inner edge of the lower lip, pixels
  /// The closed outline: upper left to right, then lower right to left (shared ends once).
  std::vector<Vec2> polygon() const;
};

/// The one definition of the opening for the warp mode of `rig` and FCPs `points`
/// (pixels, schema order; e.g. rig.neutral or a SynthesizedFace's points): each lip's
/// inner edge runs through lip.inner.L, its middle point (lip.inner.upper or
/// lip.inner.lower) and lip.inner.R, bowed away from the straight chords (real inner
/// lip lines are curves: an opened mouth is a lens, not a diamond), sampled as 13
/// points. The triangle warp's lips end on the chords, so there the layer also covers the
/// lips' thin slivers between chord and curve. A warp mode that draws the inner lips as
/// curves should take them from here, so the layer covers exactly the opened gap.
LipOpening inner_lip_opening(const FaceRig& rig, const Shape& points);

/// Colours sampled from the neutral photo (0-255 per channel, RGB; a grey photo gives
/// r = g = b).
struct MouthTones {
  std::array<double, 3> lips{};   ///< mean over the lips (between outer and inner lines)
  std::array<double, 3> skin{};   ///< per-channel median of two cheek patches
  std::array<double, 3> teeth{};  ///< off-white matched to the skin's brightness and tint
  double opening_luma = 0;        ///< mean luma inside the neutral opening (0: none)
  std::array<double, 3> opening{};  ///< mean colour inside the neutral opening (0: none)
  bool grey = false;              ///< the photo has one or two channels
};

/// The tones of the rig's neutral face in `photo`. Samples on a grid of about 1/48 of
/// the mouth width, so the cost does not grow with the photo.
MouthTones sample_mouth_tones(const Image& photo, const FaceRig& rig);

/// True when the tones say the photo's own opening shows teeth (brighter than the skin
/// and off-white, less saturated than the lips; a grey photo by brightness alone): then
/// an opening mouth carries the photo's teeth with the upper lip instead of drawing them.
bool mouth_tones_show_teeth(const MouthTones& tones);

/// The interior layer for `synthesized` FCPs on the rig's neutral face and photo:
/// empty when the opening is nowhere more than a pixel taller than in the photo, when
/// the inner lip line is shorter than 2 px, or when the photo is empty. The photo must
/// have rig.width x rig.height pixels and 1 to 4 channels (asserted).
ImageLayer draw_mouth_interior(const Image& neutral_photo, const FaceRig& rig, const Shape& synthesized);

}  // namespace mien
