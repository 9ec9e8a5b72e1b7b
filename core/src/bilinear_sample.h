#pragma once
// The one bilinear sampler of the layers drawn from the neutral photo (mouth interior,
// raised lids, eye interior): an image's colour at a point between texel centres.

#include <algorithm>
#include <array>

#include "mien/image.h"
#include "mien/types.h"

namespace mien::detail {

/// Bilinear sample between texel centres, clamped at the border, as RGB (a grey image
/// gives r = g = b).
inline std::array<double, 3> sample_rgb(const Image& image, Vec2 p) {
  const double fx = std::clamp(p.x - 0.5, 0.0, image.width - 1.0), fy = std::clamp(p.y - 0.5, 0.0, image.height - 1.0);
  const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
  const int x1 = std::min(x0 + 1, image.width - 1), y1 = std::min(y0 + 1, image.height - 1);
  const double ax = fx - x0, ay = fy - y0;
  std::array<double, 3> out{};
  const int colours = image.channels >= 3 ? 3 : 1;
  for (int c = 0; c < colours; ++c)
    out[static_cast<std::size_t>(c)] = (image.at(x0, y0, c) * (1 - ax) + image.at(x1, y0, c) * ax) * (1 - ay) +
                                       (image.at(x0, y1, c) * (1 - ax) + image.at(x1, y1, c) * ax) * ay;
  if (colours == 1) out[1] = out[2] = out[0];
  return out;
}

}  // namespace mien::detail
