#include "mien/animation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "mien/error.h"

namespace mien {

namespace {
constexpr Easing kAllEasings[] = {Easing::linear, Easing::ease_in_out, Easing::ease_in, Easing::ease_out};
}

std::string_view easing_name(Easing easing) {
  switch (easing) {
    case Easing::linear: return "linear";
    case Easing::ease_in_out: return "ease-in-out";
    case Easing::ease_in: return "ease-in";
    case Easing::ease_out: return "ease-out";
  }
  return "linear";
}

Easing parse_easing(std::string_view name) {
  std::string valid;
  for (Easing e : kAllEasings) {
    if (name == easing_name(e)) return e;
    valid += (valid.empty() ? "" : ", ") + std::string(easing_name(e));
  }
  throw UsageError("unknown easing '" + std::string(name) + "' (valid: " + valid + ")");
}

double ease(Easing easing, double u) {
  u = std::clamp(u, 0.0, 1.0);
  switch (easing) {
    case Easing::linear: return u;
    case Easing::ease_in_out: return u * u * (3.0 - 2.0 * u);
    case Easing::ease_in: return u * u;
    case Easing::ease_out: return 1.0 - (1.0 - u) * (1.0 - u);
  }
  return u;
}

EmotionVector emotion_on_path(const std::vector<EmotionVector>& keyframes, double t, Easing easing) {
  if (keyframes.empty()) throw DataError("animation: no keyframes (give at least one emotion vector)");
  if (keyframes.size() == 1) return keyframes.front();
  t = std::clamp(t, 0.0, 1.0);
  const std::size_t segments = keyframes.size() - 1;
  const double position = t * static_cast<double>(segments);
  // The last frame belongs to the last segment at u = 1, so it is the last keyframe exactly.
  const std::size_t s = std::min(segments - 1, static_cast<std::size_t>(std::floor(position)));
  const double e = ease(easing, position - static_cast<double>(s));
  const EmotionVector& a = keyframes[s];
  const EmotionVector& b = keyframes[s + 1];
  EmotionVector out{};
  for (std::size_t i = 0; i < kEmotionCount; ++i) {
    // Written so that e = 0 gives a exactly and e = 1 gives b exactly.
    out[i] = e == 1.0 ? b[i] : a[i] + (b[i] - a[i]) * e;
  }
  return out;
}

std::vector<EmotionVector> animation_frames(const std::vector<EmotionVector>& keyframes, int frames, Easing easing) {
  if (frames < 2) throw DataError("animation: " + std::to_string(frames) + " frames (at least 2 are needed)");
  if (keyframes.empty()) throw DataError("animation: no keyframes (give at least one emotion vector)");
  std::vector<EmotionVector> out;
  out.reserve(static_cast<std::size_t>(frames));
  for (int k = 0; k < frames; ++k)
    out.push_back(emotion_on_path(keyframes, static_cast<double>(k) / (frames - 1), easing));
  return out;
}

}  // namespace mien
