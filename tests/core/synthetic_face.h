#pragma once
// An FCP30-like face for tests and benchmarks: the mean neutral landmarks of the 69
// London subjects (fractions of the 675-pixel image, derived numbers only), scaled to
// any image, and a synthetic smile (mouth corners up and out, lips parted, lower lids
// raised). Shared by tests/core and bench/ (which includes it by relative path).

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mien/image.h"
#include "mien/schema.h"
#include "mien/types.h"

namespace mien::test {

/// The FCP30 index of a schema point name ("lip.inner.upper").
inline int fcp(const char* name) { return Schema::fcp30().index_of(name); }

inline constexpr std::array<std::array<double, 2>, 30> kMeanNeutralFraction = {{
    {0.3603, 0.4190}, {0.3736, 0.3935}, {0.4112, 0.3818}, {0.4462, 0.3889}, {0.4662, 0.3958},
    {0.5319, 0.3956}, {0.5517, 0.3888}, {0.5862, 0.3817}, {0.6249, 0.3931}, {0.6396, 0.4175},
    {0.3949, 0.4406}, {0.4241, 0.4266}, {0.4590, 0.4445}, {0.4244, 0.4501}, {0.5400, 0.4449},
    {0.5745, 0.4267}, {0.6042, 0.4412}, {0.5750, 0.4504}, {0.4398, 0.6008}, {0.4825, 0.5764},
    {0.4996, 0.5799}, {0.5179, 0.5764}, {0.5595, 0.5993}, {0.5255, 0.6192}, {0.5010, 0.6219},
    {0.4770, 0.6197}, {0.4633, 0.5973}, {0.5000, 0.5964}, {0.5377, 0.5973}, {0.5000, 0.5967}}};

/// Per-point smile displacement, fractions of the image side (x, y; y down).
inline constexpr std::array<std::array<double, 2>, 30> kSmileFraction = {{
    {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0},
    {0, -0.002}, {0, 0}, {0, 0}, {0, -0.006}, {0, 0}, {0, 0}, {0, -0.002}, {0, -0.006},
    {-0.018, -0.022}, {-0.004, -0.006}, {0, -0.004}, {0.004, -0.006}, {0.018, -0.022},
    {0.004, 0.006}, {0, 0.010}, {-0.004, 0.006}, {-0.014, -0.014}, {0, -0.004}, {0.014, -0.014},
    {0, 0.012}}};

/// The mean neutral face scaled to a width x height image (pixels).
inline Shape neutral_face(int width, int height) {
  Shape s;
  for (const auto& p : kMeanNeutralFraction) s.push_back({p[0] * width, p[1] * height});
  return s;
}

/// The same face smiling with the given strength (1 = the table above).
inline Shape smiling_face(int width, int height, double strength = 1.0) {
  Shape s = neutral_face(width, height);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s[i].x += strength * kSmileFraction[i][0] * width;
    s[i].y += strength * kSmileFraction[i][1] * height;
  }
  return s;
}

/// A test picture with everything that makes sampling hard: smooth gradients, sharp
/// 8-pixel checker edges and per-pixel noise (a fixed xorshift, so runs are repeatable).
/// Built field by field so it does not depend on image.cpp.
inline Image test_picture(int width, int height, int channels, std::uint32_t seed = 12345) {
  Image image;
  image.width = width;
  image.height = height;
  image.channels = channels;
  image.pixels.resize(static_cast<std::size_t>(width) * height * channels);
  std::uint32_t state = seed;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < channels; ++c) {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        const int checker = ((x / 8 + y / 8 + c) % 2) ? 90 : 0;
        const int gradient = (x * 97 / width + y * 61 / height + 40 * c) % 128;
        const int noise = static_cast<int>(state % 38);
        image.pixels[(static_cast<std::size_t>(y) * width + x) * channels + c] =
            static_cast<std::uint8_t>(checker + gradient + noise);
      }
  return image;
}

/// An FCP30 face with the jaw dropped: the lower lip's points (outer and inner) move
/// down the face by `fraction` of the mouth width (corner to corner), the mouth corners
/// by a third of that, and the inner upper lip up by a tenth of it. An explicitly opened
/// mouth for the mouth-interior tests and figures, whatever the model's prototypes do.
inline Shape open_jaw(const Shape& neutral, double fraction) {
  const Schema& s = Schema::fcp30();
  const Vec2 left = neutral[s.index_of("mouth.L.corner")], right = neutral[s.index_of("mouth.R.corner")];
  const Vec2 along = glm::normalize(right - left);
  const Vec2 down{-along.y, along.x};
  const double drop = fraction * glm::distance(left, right);
  Shape out = neutral;
  for (const char* name : {"lip.lower.L", "lip.lower.mid", "lip.lower.R", "lip.inner.lower"})
    out[s.index_of(name)] += drop * down;
  for (const char* name : {"mouth.L.corner", "mouth.R.corner"}) out[s.index_of(name)] += drop / 3 * down;
  out[s.index_of("lip.inner.upper")] -= 0.1 * drop * down;
  return out;
}

}  // namespace mien::test
