#pragma once
// Emotion vectors the model tests build again and again.
#include <cstddef>

#include "mien/types.h"

namespace mien::test {

/// Emotion e alone at strength t (the other five at 0).
inline EmotionVector single(std::size_t e, double t) {
  EmotionVector v{};
  v[e] = t;
  return v;
}

/// Emotions by name: `a` at ta, and `b` (if given) at tb, the others at 0.
inline EmotionVector named(const char* a, double ta, const char* b = nullptr, double tb = 0.0) {
  EmotionVector v{};
  v[static_cast<std::size_t>(emotion_index(a))] = ta;
  if (b) v[static_cast<std::size_t>(emotion_index(b))] = tb;
  return v;
}

}  // namespace mien::test
