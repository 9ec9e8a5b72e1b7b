#pragma once
// The cubic ease from 0 at a to 1 at b (GLSL's smoothstep), clamped outside [a, b]: the
// appearance layers' soft edges (expression texture, skin relief, lid raise, mouth
// interior) all fade with this one curve.
#include <algorithm>

namespace mien::detail {

inline double smoothstep(double a, double b, double x) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace mien::detail
