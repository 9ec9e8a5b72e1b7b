#pragma once
// The emotion sliders' one rule, shared by the CLI (--emotion), the app's sliders and
// its --exec scripts: which values are offered, and how a typed value is read.

#include <string>
#include <string_view>

#include "mien/types.h"

namespace mien {

/// The range every front end offers for each slider: 0 = neutral, 1 = the apex of the
/// posed expression (the strongest London smiles; the authored emotions' Action Unit
/// apex). The models are trained on [0, 1] and this is where they interpolate; past 1
/// (or below 0) they extrapolate: the paper's RBN1 moves an FCP by 3.5 base at
/// happy = 1.2 and 45 base at 1.5, the additive model continues linearly and folds the
/// mouth of most London faces by 1.5, and "minus surprised" is no expression at all.
/// Inside the range every bundled model stays plausible on every London face (the
/// fold limiter, fold_limit.h, included); tests/core/test_plausible_range.cpp checks it.
struct EmotionRange {
  double min;
  double max;
};
inline constexpr EmotionRange kEmotionRange{0.0, 1.0};

/// The range a training label may take: kEmotionRange from the neutral face upwards.
/// A label says how much of an expression a photo shows, from 0 (none) to 1 (its apex).
inline constexpr EmotionRange kLabelRange{0.0, kEmotionRange.max};

/// True when every value is finite and lies in `range`.
bool in_range(const EmotionVector& emotion, const EmotionRange& range);

/// True when every value lies in kEmotionRange.
bool in_emotion_range(const EmotionVector& emotion);

/// Each value clamped into kEmotionRange (a slider's drag); a non-finite value becomes 0.
EmotionVector clamp_emotion(const EmotionVector& emotion);

/// One slider value from text: decimal only (no hex, no spaces), finite, inside
/// kEmotionRange. `what` names it in the message ("happy"). UsageError otherwise.
double parse_emotion_value(std::string_view text, std::string_view what);

/// "happy=0.8,sad=0.2" (names in any order, each at most once, the rest 0) or six
/// numbers in the paper's order; "" = all zero. UsageError naming the entry for
/// anything else (unknown names, duplicates, empty entries, values out of range).
EmotionVector parse_emotion(std::string_view text);

}  // namespace mien
