#pragma once
// The smiling eye's narrowing (AU6), for the expression texture: the orbicularis oculi
// pushes the cheek up and the lower lid with it, so the lower lid rides over the bottom
// of the iris. The FCP30 eye points do not always carry that (a model trained on
// smiles whose annotator clicked the lid where it was, or a prototype that keeps the
// lids), so the layer draws the lid moved up: the photo's own lower lid (skin, lash line)
// shifted toward the upper lid by what the smile asks for and the FCPs did not already
// move, compressed back into the cheek below so that it meets the warp with no seam.

#include "mien/image.h"
#include "mien/synthesis.h"

namespace mien::detail {

/// How far (base units) a smile of `smile` (0-1, FoldDepths::smile) lifts the lower lid
/// at its middle, minus the lift `lid_rise` (base) the FCPs already have: 0 or more.
double lid_raise_amount(double smile, double lid_rise);

/// The raised lower lids of `face` on the rig's neutral face, from `neutral_photo`
/// (rig-sized, 1 to 4 channels): `amount` base units at each lower lid's middle,
/// tapering to 0 at the eye corners, never past 45% of the eye's synthesized opening.
/// Empty for amount <= 0 or an empty photo. RGBA, straight alpha.
ImageLayer draw_lid_raise(const Image& neutral_photo, const FaceRig& rig, const SynthesizedFace& face, double amount);

}  // namespace mien::detail
