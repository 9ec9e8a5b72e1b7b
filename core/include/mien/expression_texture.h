#pragma once
// The expression texture: the folds and wrinkles an expression makes in the skin,
// which a landmark warp cannot make. Moving the brows down and together does not by
// itself draw the vertical lines between them; a raised upper lip does not wrinkle the
// nose. Viewers (and both recognisers of tools/observer) read anger, disgust and fear
// largely from those lines, so without them the warped faces look neutral.
//
// In the spirit of Liu, Shan & Zhang's expression ratio images (SIGGRAPH 2001): the
// expressive face's brightness is the neutral's times a ratio that is 1 except along
// the folds, below 1 in a fold's shadow and a little above 1 on the skin it bunches.
// The ratio here is procedural, not measured: each fold is a soft line whose place
// comes from the face frame and the synthesized FCPs, and whose depth comes from how
// far the FCPs moved, so it follows the geometry of any model (authored, trained on
// real pairs, or an edited shape) instead of the slider values:
//
//  fold (Action Unit)                        deepened by
//  glabellar frown lines (AU4)               inner brows drawn together
//  horizontal forehead lines (AU1+2)         brows raised, per line where they rise
//  shadowed upper lids (AU4)                 brows lowered over the eyes
//  deep-set eyes, shaded hollows (AU4)       brows lowered further
//  nose-bridge wrinkles (AU9)                upper lip raised more than the corners
//  nasolabial folds (AU9/10, AU12, AU20)     upper lip raised, corners up, out
//  crow's feet, cheek raise (AU6)            mouth corners raised (a smile)
//  lower-lid crease (AU6/7)                  lower lids raised
//  mentolabial crease, chin boss (AU17)      lower lip pushed up
//  corner shadows (AU15)                     mouth corners pulled down
//  tension creases beside the corners (AU20) corners pulled out, not up
//  lower lids raised over the eyes (AU6)     a smile the lid FCPs do not follow
//
// A ratio r below 1 is drawn as black at alpha 1 - r ("over" then multiplies the photo
// by r exactly, keeping its hue); above 1 as white at a small alpha. So the layer is an
// ordinary ImageLayer, composited by composite_layer and by the GL renderer alike.
// At the neutral face every depth is 0 and the layer is empty.

#include <array>

#include "mien/image.h"
#include "mien/synthesis.h"
#include "mien/types.h"

namespace mien {

/// How deep each fold is, 0 (absent) to 1 (the apex of a posed expression), measured
/// from the FCP motion between the neutral and the synthesized face, each normalized
/// in its own face frame (base units). Each depth is a clamped linear ramp of one
/// motion, so it is continuous and never decreases as that motion grows.
struct FoldDepths {
  double frown = 0;         ///< AU4: inner brows drawn together
  /// AU1+2: the forehead lines' depth above each brow point (FCP30 0-9), from that
  /// point's raise: the middle only for sad's inner raise, the whole width for surprise.
  std::array<double, 10> forehead{};
  double brow_shadow = 0;   ///< AU4: brows lowered (their mean over points 1-8)
  /// AU4: brows lowered past a smile's slight lowering: the overhang shades the eyes
  double deep_set = 0;
  double nose = 0;          ///< AU9: upper lip raised beyond the corners' raise
  double nasolabial = 0;    ///< the largest of nose, smile and 0.6 x corners pulled out
  double smile = 0;         ///< AU6/12: mouth corners raised
  double lids = 0;          ///< AU6/7: lower lids raised
  double chin = 0;          ///< AU17: lower lip pushed up
  double corners_down = 0;  ///< AU15: mouth corners lowered
  double stretch = 0;       ///< AU20: mouth corners pulled out, not up (fear)
  /// AU6: how far (base units) the lower lids still rise over the eyes, drawn by the
  /// layer: a smile's lift less what the lower-lid FCPs already rose (lid_raise.h).
  double eye_narrowing = 0;

  bool any() const {
    for (double f : forehead)
      if (f > 0) return true;
    return frown > 0 || brow_shadow > 0 || deep_set > 0 || eye_narrowing > 0 || nose > 0 || nasolabial > 0 || smile > 0 || lids > 0 || chin > 0 || corners_down > 0 || stretch > 0;
  }
};

/// The fold depths of `synthesized` FCPs against the `neutral` ones (pixels, FCP30
/// order). DataError when either face frame is degenerate or a size is not the schema's.
FoldDepths measure_fold_depths(const Shape& neutral, const Shape& synthesized);

/// The texture layer (black shadows and faint white highlights, straight alpha) for the
/// synthesized `face` on the rig's neutral face: empty when no fold has any depth. Its
/// pixels lie within the face: horizontally within the outer brow ends widened by 15% of
/// their distance, vertically from 2.6 base above the eye line to 0.6 base below the
/// lower lip (forehead lines to chin crease). A shadow multiplies the photo, so dark and
/// light skin get the same relative fold. The neutral photo (rig-sized; may be empty)
/// shapes the forehead lines: none over hair or brows, and the creases it shows at rest
/// deepen (skin_relief.h); an empty photo gives the lines alone.
ImageLayer draw_expression_texture(const Image& neutral_photo, const FaceRig& rig, const SynthesizedFace& face);

}  // namespace mien
