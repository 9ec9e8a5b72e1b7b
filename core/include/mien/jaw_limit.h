#pragma once
// Keeps mixed jaw drops inside what a jaw can open. Surprise (AU26) drops the lower lip
// with the jaw, fear parts the lips too, and an additive model sums the two drops with no
// limit, although an adult jaw opens at most 40-60 mm at the incisors (the maximal mouth
// opening; 1.3 base is 42 mm at 1 base ~ 32 mm, the lower end of that range, the mouth
// stretched wide open, AU27). So the lower lip's drop d (FCP 24, down along the face,
// base units) is passed through a saturating curve: unchanged up to kJawKnee (above the
// strongest single emotion's jaw), then bending smoothly (C1, slope 1 at the knee)
// towards kMaxJawDrop, which it never reaches:
//   f(d) = d                                              for d <= knee
//   f(d) = knee + (max - knee) (1 - exp(-(d - knee) / (max - knee)))   above it.
// The lower lip's points (23, 24, 25 and the inner lower lip 29) have their motion along
// the face's vertical scaled by f(d) / d; their sideways motion and every other point
// are the model's. Every single emotion comes back bit for bit; a mixture's jaw opens
// less than the sum, continuously and monotonically along a slider.

#include "mien/types.h"

namespace mien {

/// Lower lip drops (base units, FCP 24 along the face's down) up to this are the model's.
inline constexpr double kJawKnee = 0.8;
/// The lower lip never drops this far (base units): a jaw opened as wide as it goes.
inline constexpr double kMaxJawDrop = 1.3;

/// The saturating curve above: the drop a synthesized face shows for a model's drop `d`.
double limited_jaw_drop(double d);

/// `synthesized` (pixels, FCP30 order) with the lower lip's drop limited as above.
/// Shapes other than FCP30 come back unchanged.
Shape limit_jaw_drop(const Shape& neutral, const Shape& synthesized);

/// The lower lip's drop (FCP 24, down along the face of `neutral`'s frame), base units.
double jaw_drop(const Shape& neutral, const Shape& points);

}  // namespace mien
