#pragma once
// Help for placing the next point where the points crowd (the mouth at fit zoom):
// where the points not yet placed probably are, whether the next one lies in a crowded
// region, and where to put its name so it hides neither the cursor nor the points
// near it. Pure geometry in image pixels / screen points: no ImGui, no GL.

#include <optional>
#include <vector>

#include "mien/schema.h"
#include "mien/types.h"

namespace mien::gui {

/// The template face (any scale: the schematic, normalized to [0,1]^2) mapped onto the
/// placed points by the least-squares similarity transform (scale, rotation, shift)
/// between the template's first placed.size() points and them. Returns every point
/// of the template so mapped; empty when fewer than two points are placed, the
/// template is shorter than `placed`, or the placed points coincide.
Shape predict_points(const Shape& templ, const Shape& placed);

struct Box {
  Vec2 min{0, 0};
  Vec2 max{0, 0};
};

/// The region to zoom to for placing point `next`: the box of its group's points
/// (placed where placed, else predicted), grown by `margin` of its size on each side,
/// when the region is crowded at `scale` (screen points per image pixel): the nearest
/// other point of the group lies closer than `min_spacing` screen points to `next`.
/// nullopt when not crowded, or for a `next` out of range.
std::optional<Box> crowded_region(const Schema& schema, const Shape& placed, const Shape& predicted, int next,
                                  double scale, double min_spacing, double margin = 0.35);

/// Where a label of `size` goes near `cursor` (top-left corner, screen points): one of
/// the four positions diagonal to the cursor, `gap` away, the one covering the fewest
/// of `points` (each counted with a radius of `gap`); ties keep the first of
/// bottom-right, top-right, bottom-left, top-left.
Vec2 label_position(Vec2 cursor, Vec2 size, const std::vector<Vec2>& points, double gap);

}  // namespace mien::gui
