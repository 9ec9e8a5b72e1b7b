#pragma once
// The frame maths of an expression animation, shared by `mien animate` and the app's
// animation export: a path through emotion vectors (keyframes), sampled at evenly
// spaced times, each segment timed by an easing curve.
//
//   frames F >= 2, keyframes K >= 2: frame k sits at t = k / (F - 1) along the path;
//   the path has K - 1 segments of equal duration; inside segment s the local time
//   u in [0, 1] is eased, and the emotion is (1 - e(u)) key[s] + e(u) key[s + 1].
//
// So the first frame is exactly the first keyframe and the last exactly the last, and
// with linear easing from neutral to a mixture the frames are the mixture scaled by
// k / (F - 1), which is what the app has always exported.

#include <string_view>
#include <vector>

#include "mien/types.h"

namespace mien {

enum class Easing {
  linear,       ///< e(u) = u: constant speed (the app's export)
  ease_in_out,  ///< smoothstep 3u^2 - 2u^3: starts and ends at rest, so a path pauses at each keyframe
  ease_in,      ///< u^2: starts at rest
  ease_out,     ///< 1 - (1 - u)^2: ends at rest
};

/// "linear" | "ease-in-out" | "ease-in" | "ease-out".
std::string_view easing_name(Easing easing);
/// UsageError listing the valid names for anything else.
Easing parse_easing(std::string_view name);

/// e(u) for u in [0, 1] (clamped outside): e(0) = 0, e(1) = 1, monotone.
double ease(Easing easing, double u);

/// The emotion at path time t in [0, 1] (clamped) through `keyframes` (at least one;
/// a single keyframe is a still). DataError when `keyframes` is empty.
EmotionVector emotion_on_path(const std::vector<EmotionVector>& keyframes, double t, Easing easing);

/// The `frames` emotions of an animation through `keyframes` (see above). DataError for
/// fewer than 2 frames or no keyframes.
std::vector<EmotionVector> animation_frames(const std::vector<EmotionVector>& keyframes, int frames,
                                            Easing easing = Easing::linear);

}  // namespace mien
