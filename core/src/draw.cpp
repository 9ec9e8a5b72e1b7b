// CPU mark-up for diagnostic PNGs (see draw.h). stb_easy_font gives text as quads.
#include "mien/draw.h"

#include <algorithm>
#include <cmath>
#include <vector>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#endif
#include <stb_easy_font.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace mien::draw {
namespace {

void blend_pixel(Image& image, int x, int y, Colour c) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
  std::uint8_t* p = image.row(y) + static_cast<std::size_t>(x) * image.channels;
  const int a = c[3];
  auto mix = [a](std::uint8_t dst, std::uint8_t src) {
    return static_cast<std::uint8_t>((src * a + dst * (255 - a) + 127) / 255);
  };
  if (image.channels >= 3) {
    for (int k = 0; k < 3; ++k) p[k] = mix(p[k], c[static_cast<std::size_t>(k)]);
    if (image.channels == 4) p[3] = std::max(p[3], c[3]);
  } else {
    const auto grey = static_cast<std::uint8_t>((299 * c[0] + 587 * c[1] + 114 * c[2]) / 1000);
    p[0] = mix(p[0], grey);
    if (image.channels == 2) p[1] = std::max(p[1], c[3]);
  }
}

}  // namespace

void rect(Image& image, double x0, double y0, double x1, double y1, Colour colour) {
  // A pixel is inside when its centre is: the same rule the warper uses.
  const int ix0 = std::max(0, static_cast<int>(std::ceil(x0 - 0.5)));
  const int iy0 = std::max(0, static_cast<int>(std::ceil(y0 - 0.5)));
  const int ix1 = std::min(image.width, static_cast<int>(std::ceil(x1 - 0.5)));
  const int iy1 = std::min(image.height, static_cast<int>(std::ceil(y1 - 0.5)));
  for (int y = iy0; y < iy1; ++y)
    for (int x = ix0; x < ix1; ++x) blend_pixel(image, x, y, colour);
}

void disc(Image& image, Vec2 centre, double radius, Colour colour) {
  const int x0 = static_cast<int>(std::floor(centre.x - radius));
  const int x1 = static_cast<int>(std::ceil(centre.x + radius));
  const int y0 = static_cast<int>(std::floor(centre.y - radius));
  const int y1 = static_cast<int>(std::ceil(centre.y + radius));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double dx = x + 0.5 - centre.x, dy = y + 0.5 - centre.y;
      if (dx * dx + dy * dy <= radius * radius) blend_pixel(image, x, y, colour);
    }
}

void line(Image& image, Vec2 from, Vec2 to, double width, Colour colour) {
  const double r = std::max(0.5, width / 2);
  const int x0 = static_cast<int>(std::floor(std::min(from.x, to.x) - r));
  const int x1 = static_cast<int>(std::ceil(std::max(from.x, to.x) + r));
  const int y0 = static_cast<int>(std::floor(std::min(from.y, to.y) - r));
  const int y1 = static_cast<int>(std::ceil(std::max(from.y, to.y) + r));
  const Vec2 d = to - from;
  const double len2 = d.x * d.x + d.y * d.y;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const Vec2 p{x + 0.5, y + 0.5};
      const double t = len2 > 0 ? std::clamp(((p.x - from.x) * d.x + (p.y - from.y) * d.y) / len2, 0.0, 1.0) : 0.0;
      const Vec2 q = from + t * d;
      const double dist2 = (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y);
      if (dist2 <= r * r) blend_pixel(image, x, y, colour);
    }
}

double text_width(std::string_view s, double scale) {
  std::string copy(s);
  return stb_easy_font_width(copy.data()) * scale;
}

double text(Image& image, Vec2 at, std::string_view s, double scale, Colour colour) {
  std::string copy(s);
  // Each character needs at most ~60 quads; 4 vertices x 16 bytes each.
  std::vector<char> buffer(copy.size() * 270 * 4 + 1024);
  const int quads = stb_easy_font_print(0, 0, copy.data(), nullptr, buffer.data(),
                                        static_cast<int>(buffer.size()));
  const float* v = reinterpret_cast<const float*>(buffer.data());
  for (int q = 0; q < quads; ++q) {
    const float* quad = v + q * 16;  // 4 vertices of (x, y, z, colour)
    const double qx0 = quad[0], qy0 = quad[1], qx1 = quad[8], qy1 = quad[9];
    rect(image, at.x + qx0 * scale, at.y + qy0 * scale, at.x + qx1 * scale, at.y + qy1 * scale, colour);
  }
  return text_width(s, scale);
}

void blit(Image& canvas, const Image& tile, int x, int y) {
  const Image converted = tile.channels == canvas.channels ? tile : convert_channels(tile, canvas.channels);
  for (int ty = 0; ty < converted.height; ++ty) {
    const int cy = y + ty;
    if (cy < 0 || cy >= canvas.height) continue;
    for (int tx = 0; tx < converted.width; ++tx) {
      const int cx = x + tx;
      if (cx < 0 || cx >= canvas.width) continue;
      for (int c = 0; c < canvas.channels; ++c) canvas.at(cx, cy, c) = converted.at(tx, ty, c);
    }
  }
}

}  // namespace mien::draw
