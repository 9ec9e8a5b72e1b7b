#pragma once
// Keeps a squint from shutting the eye. A model adds the same normalized lid motion to
// every face, but eyes differ: the London neutral eyes open 0.15-0.34 base (top to
// bottom lid, median 0.24), and anger's tightened lids (AU7) or disgust's wrinkled nose
// (AU9) close an eye by 0.11-0.16 base, which on the narrowest eyes (London 101, 112)
// leaves a slit or nothing. A tightened lid narrows the eye; it does not close it. So
// each eye's top and bottom lid points move by s * (synthesized - neutral) with the
// largest s <= 1 that leaves the eye at least (1 - kMaxLidClosure) of its neutral
// opening. Most faces, and every smile, come back unchanged; where it engages the
// closure stops growing (constant, continuous, monotone along a slider).

#include "mien/types.h"

namespace mien {

/// The largest share of its neutral opening (top to bottom lid FCP, along the face's
/// vertical) a synthesized eye may lose.
inline constexpr double kMaxLidClosure = 0.6;

/// `synthesized` (pixels, FCP30 order) with each eye's lid motion scaled down as above.
/// Points other than the lids come back bit for bit, and so does every eye that keeps
/// enough opening. Shapes other than FCP30 come back unchanged; an eye whose neutral
/// lids do not open (top at or below bottom) is left as the model says.
Shape limit_lid_closure(const Shape& neutral, const Shape& synthesized);

}  // namespace mien
