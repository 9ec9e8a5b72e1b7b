#pragma once
// The tests' one image comparer: the CPU warper's quality tests, the GPU-CPU parity
// tests and the CLI's mien_test_imgdiff all measure differences with it.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <functional>
#include <string>

#include "mien/image.h"

namespace mien::test {

/// How two images of one size and channel count differ over the pixels compared.
struct ImageDifference {
  std::size_t pixels = 0;      ///< pixels compared
  std::size_t differing = 0;   ///< of those, with some channel different
  std::size_t within_one = 0;  ///< of those, with every channel within 1 level
  int max = 0;                 ///< largest difference of one channel, levels
  double mean = 0.0;           ///< mean absolute difference per channel value, levels
  double psnr = INFINITY;      ///< 10 log10(255^2 / mean squared difference), dB
};

/// Compares a and b (same size and channels: the caller checks) over the pixels for
/// which `include(x, y)` holds (all pixels when it is empty).
inline ImageDifference compare_images(const Image& a, const Image& b,
                                      const std::function<bool(int x, int y)>& include = {}) {
  ImageDifference d;
  double sum = 0.0, sum_squares = 0.0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      if (include && !include(x, y)) continue;
      int worst = 0;
      for (int c = 0; c < a.channels; ++c) {
        const int e = std::abs(int(a.at(x, y, c)) - int(b.at(x, y, c)));
        worst = std::max(worst, e);
        sum += e;
        sum_squares += double(e) * e;
      }
      ++d.pixels;
      if (worst > 0) ++d.differing;
      if (worst <= 1) ++d.within_one;
      d.max = std::max(d.max, worst);
    }
  const double values = static_cast<double>(d.pixels) * a.channels;
  if (values > 0) {
    d.mean = sum / values;
    if (sum_squares > 0) d.psnr = 10 * std::log10(255.0 * 255.0 / (sum_squares / values));
  }
  return d;
}

/// "" when equal, else where and how two images first differ (for INFO on a CHECK).
inline std::string first_difference(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height || a.channels != b.channels)
    return "sizes differ: " + std::to_string(a.width) + "x" + std::to_string(a.height) + "x" +
           std::to_string(a.channels) + " vs " + std::to_string(b.width) + "x" + std::to_string(b.height) +
           "x" + std::to_string(b.channels);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < a.channels; ++c)
        if (a.at(x, y, c) != b.at(x, y, c))
          return "first difference at (" + std::to_string(x) + ", " + std::to_string(y) + ") channel " +
                 std::to_string(c) + ": " + std::to_string(a.at(x, y, c)) + " vs " +
                 std::to_string(b.at(x, y, c));
  return "";
}

}  // namespace mien::test
