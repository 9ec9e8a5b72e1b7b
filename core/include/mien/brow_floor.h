#pragma once
// Keeps lowered brows above the eyes. The corrugator and the procerus (AU4, and AU9's
// procerus) pull the brows down until their soft tissue sits on the upper lids: a deep
// frown hoods the eye, it does not push the brow through it. An additive model moves the
// brow points by the same amount on every face, however close to the eyes a face's brows
// sit at rest (London: the inner brow ends 0.38-0.94 base above the eye line, median
// 0.56), so a strong frown took low-set brows onto the lids (the fold limiter then held
// the whole brow back, London 021) and the inner ends down to the eye line.
//
// Each brow point's clearance c (FCP 1-8; the outer ends 0 and 9 lie beside the eye,
// not over it, base units along the face's up) is its height
// above the upper lid line beneath it: the neutral lid through the eye's outer corner,
// top and inner corner, piecewise linear along the eye line, held level beyond the
// corners (so the inner brow ends stand over the inner eye corners). The neutral lid,
// not the synthesized one: the brow comes down onto the orbit's rim and the lid's fold,
// which stay where they are when the lid's margin (the FCP) rises in a stare. Above a knee k
// the model's clearance is kept; below it the clearance bends smoothly (C1, slope 1 at
// the knee) towards a floor m it never reaches:
//   f(c) = c                               for c >= k
//   f(c) = m + (k - m) exp((c - k) / (k - m))   below it,
// with k = min(kBrowKnee, c0) and m = kBrowFloor * k / kBrowKnee for a face whose
// neutral clearance c0 is already under the knee (so the neutral face comes back
// exactly). Only the points' motion along the face's vertical changes; their motion
// along the eye line (the frown's inward pull, brow_limit.h) is the model's. Raised
// brows, and brows lowered no nearer than the knee, come back bit for bit; along a
// slider the brows keep coming down, ever slower (continuous, monotone).
// Measured (observer, the first 20 London subjects, angry = 1 as bundled then): face-api
// 65% -> 70% angry (mean p 0.65 -> 0.68), human 60% -> 55% (0.49 -> 0.49).

#include "mien/types.h"

namespace mien {

/// Brow clearances (base units above the upper lid line) down to this are the model's.
inline constexpr double kBrowKnee = 0.30;
/// A brow's upper edge never comes nearer the lid line than this (base units, ~5 mm:
/// about a brow's own height, so the brow's lower edge reaches the lid).
inline constexpr double kBrowFloor = 0.15;

/// The saturating curve above for a knee `knee` and floor `floor` (base units).
double limited_brow_clearance(double clearance, double knee = kBrowKnee, double floor = kBrowFloor);

/// Brow point `i`'s (0-9) clearance in `points` (pixels, FCP30) above `neutral`'s upper
/// lid line beneath it, in base units of `neutral`'s frame.
double brow_clearance(const Shape& neutral, const Shape& points, int i);

/// `synthesized` (pixels, FCP30 order) with the brows held above the lids as above.
/// Shapes other than FCP30 come back unchanged.
Shape limit_brow_descent(const Shape& neutral, const Shape& synthesized);

}  // namespace mien
