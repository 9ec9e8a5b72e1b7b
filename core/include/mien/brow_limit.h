#pragma once
// Keeps mixed frowns from pinching the brows into one. Angry (AU4), fear and sad (AU1+4)
// each pull the inner brow ends (FCP 4 and 5) towards the midline, and an additive model
// sums those pulls with no limit: on the bundled default face the inner ends lie 43 px
// apart at neutral, 21 px under angry alone, 8.8 px under sad + angry and 4.7 px under
// angry + fear, where the two brows meet in one V (a beak). The corrugator draws the brows
// together until the skin between them bunches; it does not make them touch. So the
// along-the-eye-line motion of the inner brow points (4, 5) and of their neighbours (3, 6,
// so the brow keeps its shape) is scaled by the largest s <= 1 that leaves the inner ends
// at least kMinBrowGap of their neutral gap. The points' vertical motion is untouched.
// Every single emotion (the strongest, angry, leaves about half of the gap) and every
// smile comes back bit for bit; where it engages the gap stops shrinking (constant,
// continuous, monotone along a slider).

#include "mien/types.h"

namespace mien {

/// The smallest share of its neutral gap (inner brow ends, FCP 4 to 5, along the eye
/// line) a synthesized face keeps between its brows.
inline constexpr double kMinBrowGap = 0.45;

/// `synthesized` (pixels, FCP30 order) with the brows' inward motion scaled down as above.
/// Points other than 3-6 come back bit for bit, and so does every face that keeps enough
/// gap. Shapes other than FCP30 come back unchanged; brows whose neutral inner ends do not
/// lie in order along the eye line (4 left of 5) are left as the model says.
Shape limit_brow_gap(const Shape& neutral, const Shape& synthesized);

/// The inner brow ends' gap (FCP 4 to 5) along the eye line of `neutral`'s frame, in
/// base units of that frame: the figure limit_brow_gap holds (for reports and tests).
double brow_gap(const Shape& neutral, const Shape& points);

}  // namespace mien
