#include "mien/model_reach.h"

#include <algorithm>
#include <cmath>

namespace mien {

std::vector<std::size_t> inert_emotions(const ExpressionModel& model, double bound) {
  const std::vector<double> at_rest = model.displacement_vector(EmotionVector{});
  std::vector<std::size_t> inert;
  for (std::size_t e = 0; e < kEmotionCount; ++e) {
    EmotionVector emotion{};
    emotion[e] = kEmotionRange.max;
    const std::vector<double> moved = model.displacement_vector(emotion);
    double largest = 0.0;  // the largest FCP move, base units (x, y pairs)
    for (std::size_t i = 0; i + 1 < moved.size(); i += 2)
      largest = std::max(largest, std::hypot(moved[i] - at_rest[i], moved[i + 1] - at_rest[i + 1]));
    if (largest <= bound) inert.push_back(e);
  }
  return inert;
}

}  // namespace mien
