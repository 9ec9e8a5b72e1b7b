#pragma once
// Point numbers and contour lines over an image view (View > Point numbers, View >
// Contour lines), in Annotate and Mix. The lines are the schema's contours
// (docs/fcp30.md, assets/fcp30.json: the lip lines) plus each brow as a chain and
// each eye as a loop, so a point clicked into the wrong place shows as a kink.

#include <utility>
#include <vector>

#include <imgui.h>

#include "gui/image_view.h"
#include "mien/schema.h"
#include "mien/types.h"

namespace mien::gui {

/// The segments drawn: the schema's contour edges, then the brow chains and eye loops
/// (by point name; a schema without those names gets only its contours). No duplicates.
std::vector<std::pair<int, int>> display_contours(const Schema& schema);

struct PointLabelOptions {
  bool numbers = false;
  bool contours = false;
};

/// Draws the segments whose both ends are placed, and each placed point's number
/// beside it, clipped to the view's viewport.
void draw_point_labels(ImDrawList* draw, const ImageView& view, const Schema& schema, const Shape& points,
                       const PointLabelOptions& options);

}  // namespace mien::gui
