#pragma once
// What the neutral photo says about the skin an expression folds, for the expression
// texture (expression_texture.h): which destination pixel shows which photo pixel (the
// warp's inverse), where the forehead is bare skin (not hair, brows or background), and
// where it already has horizontal creases and how deep. Real forehead lines deepen
// where the skin already creases: a 60-year-old's photo shows them at rest, a
// 20-year-old's hardly at all, so the same brow raise folds the two differently.

#include <array>
#include <vector>

#include "mien/image.h"
#include "mien/mesh.h"
#include "mien/types.h"

namespace mien::detail {

/// For each pixel of a destination box, the neutral-photo point it shows (pixel
/// coordinates, centres at +0.5): the warp's own triangles run backwards.
struct WarpInverse {
  int x0 = 0, y0 = 0, width = 0, height = 0;
  std::vector<Vec2> source;
  std::vector<unsigned char> valid;  ///< 0 where no moved triangle covers the pixel
  /// The source of destination pixel (x, y); false outside the box or uncovered.
  bool at(int x, int y, Vec2& out) const;
};

/// The inverse of the warp that takes `mesh` (neutral vertices) to `moved` vertices,
/// over the destination box [x0, x1) x [y0, y1).
WarpInverse invert_warp(const Mesh& mesh, const std::vector<Vec2>& moved, int x0, int y0, int x1, int y1);

/// The skin's colour (RGB; grey photos r = g = b): the median of a patch between the
/// inner brows of `neutral` (FCP30, pixels). Zeros for an empty photo.
std::array<double, 3> skin_tone(const Image& photo, const Shape& neutral);

/// The neutral photo's forehead, sampled on its own pixel grid over a box from the
/// brows to about 1.6 base above them.
struct ForeheadSkin {
  int x0 = 0, y0 = 0, width = 0, height = 0;
  /// How much darker than the skin a finger's width above and below each pixel is
  /// (relative luma, 0 where it is not a dark horizontal line): existing creases.
  std::vector<float> valley;
  /// 1 on bare skin, 0 on hair, brows and background, soft between.
  std::vector<float> skin;
  /// Mean valley over the bare skin: how creased the forehead already is at rest
  /// (London: 0.0003-0.0007 on smooth young foreheads, 0.001-0.002 on lined ones).
  double roughness = 0;
  bool empty() const { return width == 0 || height == 0; }
  /// Bilinear samples at a photo point; outside the box: no valley, bare skin.
  double valley_at(Vec2 p) const;
  double skin_at(Vec2 p) const;
};

/// The forehead of `neutral` (FCP30, pixels) in `photo` (1 to 4 channels); empty for an
/// empty photo or a box outside it.
ForeheadSkin read_forehead(const Image& photo, const Shape& neutral);

}  // namespace mien::detail
