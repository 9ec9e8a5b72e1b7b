#include "mien/types.h"

#include <cstdio>

namespace mien {

int emotion_index(std::string_view name) {
  for (std::size_t i = 0; i < kEmotionCount; ++i)
    if (kEmotionNames[i] == name) return static_cast<int>(i);
  return -1;
}

std::string format_emotion(const EmotionVector& e) {
  // Zero components are left out so messages stay short ("happy=0.8,sad=0.2");
  // the all-zero vector reads "neutral".
  std::string out;
  for (std::size_t i = 0; i < kEmotionCount; ++i) {
    if (e[i] == 0.0) continue;
    char value[32];
    std::snprintf(value, sizeof value, "%g", e[i]);
    if (!out.empty()) out += ',';
    out += kEmotionNames[i];
    out += '=';
    out += value;
  }
  return out.empty() ? std::string("neutral") : out;
}

}  // namespace mien
