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

}  // namespace mien::test
