#pragma once
// Small CPU drawing helpers for the PNGs the CLI writes (annotation overlays, contact
// sheets, plots). Not the warp: these only mark up images. Coordinates in pixels.

#include <array>
#include <cstdint>
#include <string_view>

#include "mien/image.h"
#include "mien/types.h"

namespace mien::draw {

using Colour = std::array<std::uint8_t, 4>;  ///< RGBA; alpha blends over the image

inline constexpr Colour kWhite{255, 255, 255, 255};
inline constexpr Colour kBlack{0, 0, 0, 255};
inline constexpr Colour kRed{230, 40, 40, 255};
inline constexpr Colour kGreen{40, 200, 60, 255};
inline constexpr Colour kBlue{40, 110, 240, 255};
inline constexpr Colour kYellow{250, 210, 30, 255};

/// Filled disc centred at `centre` (pixel coordinates, centres at +0.5).
void disc(Image& image, Vec2 centre, double radius, Colour colour);
/// Line of the given width (anti-aliasing: none; these are diagnostics).
void line(Image& image, Vec2 from, Vec2 to, double width, Colour colour);
/// Axis-aligned filled rectangle [x0, x1) x [y0, y1).
void rect(Image& image, double x0, double y0, double x1, double y1, Colour colour);
/// Text with stb_easy_font (ASCII), top-left at `at`, each font unit `scale` pixels.
/// Returns the drawn width in pixels.
double text(Image& image, Vec2 at, std::string_view s, double scale, Colour colour);
/// Width in pixels text() would use.
double text_width(std::string_view s, double scale);
/// Copies `tile` into `canvas` with its top-left at (x, y), clipped; channel counts
/// converted to the canvas's.
void blit(Image& canvas, const Image& tile, int x, int y);

}  // namespace mien::draw
