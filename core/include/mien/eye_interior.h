#pragma once
// The eye interior: what shows between lids that open further than in the neutral photo.
// Without it the warp fills a raised upper lid's gap by stretching the whole eye: the
// iris becomes a tall oval (fear + surprised on the bundled face: 16.8 -> 29.5 px of
// opening, all of it iris and sclera stretched), where a real widened eye (AU5) shows a
// band of white sclera above a round iris, the cue a viewer reads as fear or surprise.
//
// The layer is RGBA in destination pixels (synthesis.h ImageLayer, composited "over" by
// composite_layer and by the GL renderer alike). Per eye whose synthesized opening (upper
// to lower lid FCP along the face's vertical) exceeds the neutral one, its alpha covers
// the synthesized aperture: the neutral lid lines (smooth curves through the corners and
// the lid FCP) carried through the warp's own mesh, so the layer ends where the warped
// lash lines are, clipped a little inside them so the lashes stay the photo's. Inside:
//  - the neutral eyeball, unstretched: the eye's similarity frame (its two corners, fixed
//    to the skull as the eyeball is) maps each pixel to the neutral photo, so the iris and
//    sclera keep their neutral size and place while the lid opens over them;
//  - where that lands outside the neutral aperture (the band the raised lid uncovers, and
//    the lid's own shadow just under the neutral lid line), a fill: the iris's hidden top
//    continued as a circle (each ring's colour from where the photo shows that ring), the rest
//    sclera in the photo's own sclera colour either side of the iris, with a soft shadow
//    under the raised lid.
// An eye that narrows or keeps its opening gets nothing; the layer fades in over the
// first kEyeGrowthRamp of growth, so it never pops along a slider.

#include <array>
#include <vector>

#include "mien/image.h"
#include "mien/synthesis.h"
#include "mien/types.h"

namespace mien {

/// Over this growth of an eye's opening (base units) the layer fades in from nothing.
inline constexpr double kEyeGrowthRamp = 0.015;

/// FCP30 indices of one eye (docs/fcp30.md).
struct EyeLandmarks {
  int outer, top, inner, bottom;
};
/// The image-left eye (10-13) and the image-right eye (16, 15, 14, 17).
inline constexpr std::array<EyeLandmarks, 2> kEyeLandmarks = {EyeLandmarks{10, 11, 12, 13},
                                                               EyeLandmarks{16, 15, 14, 17}};

/// The iris found in the neutral photo, in pixels of that photo.
struct IrisEstimate {
  Vec2 centre{0, 0};
  double radius = 0;
  /// False when the eye's columns showed no dark blob with enough contrast: centre and
  /// radius are then the typical ones (mid-eye, 0.22 of the eye's length).
  bool found = false;
};

/// The iris of eye `eye` (0: image-left, 1: image-right) on `neutral` FCP30 points
/// (pixels) in `photo` (1 to 4 channels): the darkest run of columns across the eye's
/// middle (its width is the diameter) and its lower edge in the centre column.
IrisEstimate find_iris(const Image& photo, const Shape& neutral, int eye);

/// Each eye's synthesized opening minus its neutral one (top to bottom lid FCP along
/// the face's vertical), base units; negative for an eye that narrows.
std::array<double, 2> eye_opening_growth(const Shape& neutral, const Shape& synthesized);

/// The aperture of eye `eye` as the warp draws it: the neutral upper and lower lid
/// curves mapped through rig.mesh from its neutral vertices to face.moved, each from the
/// outer to the inner corner (pixels, 25 points). The lower lid runs through the corners
/// and its FCP; the upper lid through the corners, fitted to the lash line of
/// `neutral_photo` (its FCP, the mean of two lid points, often lies a little under it).
struct EyeAperture {
  std::vector<Vec2> upper, lower;
};
EyeAperture warped_eye_aperture(const Image& neutral_photo, const FaceRig& rig, const SynthesizedFace& face, int eye);

/// The interior layer for `face` on the rig's neutral face and photo: empty when no eye
/// opens wider than in the photo, for a shape that is not FCP30, or an empty photo. The
/// photo must have rig.width x rig.height pixels (else empty).
ImageLayer draw_eye_interior(const Image& neutral_photo, const FaceRig& rig, const SynthesizedFace& face);

}  // namespace mien
