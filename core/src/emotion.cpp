#include "mien/emotion.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <vector>

#include "mien/error.h"

namespace mien {

bool in_range(const EmotionVector& emotion, const EmotionRange& range) {
  return std::all_of(emotion.begin(), emotion.end(),
                     [&](double v) { return std::isfinite(v) && v >= range.min && v <= range.max; });
}

bool in_emotion_range(const EmotionVector& emotion) { return in_range(emotion, kEmotionRange); }

EmotionVector clamp_emotion(const EmotionVector& emotion) {
  EmotionVector out = emotion;
  for (double& v : out) v = std::isfinite(v) ? std::clamp(v, kEmotionRange.min, kEmotionRange.max) : 0.0;
  return out;
}

double parse_emotion_value(std::string_view text, std::string_view what) {
  const std::string name(what);
  const std::string s(text);
  // from_chars: decimal only (no hex, no leading spaces), the whole text or nothing.
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc{} || end != s.data() + s.size() || !std::isfinite(v))
    throw UsageError("emotion " + name + ": expected a number, got '" + s + "'");
  if (v < kEmotionRange.min || v > kEmotionRange.max) {
    char range[64];
    std::snprintf(range, sizeof range, "[%g, %g]", kEmotionRange.min, kEmotionRange.max);
    throw UsageError("emotion " + name + "=" + s + " is outside " + range +
                     ": the sliders offer only what stays a plausible face");
  }
  return v;
}

EmotionVector parse_emotion(std::string_view text_view) {
  const std::string text(text_view);
  EmotionVector e{};
  if (text.empty()) return e;
  if (text.back() == ',' || text.front() == ',' || text.find(",,") != std::string::npos)
    throw UsageError("emotion: empty entry in '" + text + "'");
  std::vector<std::string> parts;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    parts.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  const bool named = text.find('=') != std::string::npos;
  if (!named) {
    if (parts.size() != kEmotionCount)
      throw UsageError("emotion: expected name=value pairs (happy=0.8,sad=0.2) or six numbers in the order "
                       "happy,sad,angry,fear,surprised,disgusted");
    for (std::size_t i = 0; i < kEmotionCount; ++i) e[i] = parse_emotion_value(parts[i], kEmotionNames[i]);
    return e;
  }
  std::array<bool, kEmotionCount> seen{};
  for (const auto& part : parts) {
    const auto eq = part.find('=');
    if (eq == std::string::npos) throw UsageError("emotion: '" + part + "' is not name=value");
    const std::string name = part.substr(0, eq);
    const int index = emotion_index(name);
    if (index < 0)
      throw UsageError("emotion: unknown emotion '" + name + "' (one of happy, sad, angry, fear, surprised, disgusted)");
    if (seen[static_cast<std::size_t>(index)]) throw UsageError("emotion: " + name + " is given twice");
    seen[static_cast<std::size_t>(index)] = true;
    e[static_cast<std::size_t>(index)] = parse_emotion_value(part.substr(eq + 1), name);
  }
  return e;
}

}  // namespace mien
