// Step 5, Displacements: the model's 60 outputs as arrows in the shared frame (units
// of base, y up), then de-normalized with this face's frame onto the photo.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "gl/overlay_renderer.h"
#include "gui/teach_charts.h"
#include "gui/teach_view.h"
#include "mien/face_frame.h"

namespace mien::gui {

ImU32 teach_group_colour(const std::string& group);

void TeachView::draw_displacements(const TeachInputs& in, ImVec2 min, ImVec2 size) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const Schema& schema = *in.schema;
  const FaceFrame frame = FaceFrame::of(*in.neutral, schema);
  const Shape normal = frame.to_normalized(*in.neutral);
  const std::vector<double> d = in.model->displacement_vector(in.emotion);
  const FaceRig& r = rig(in);
  const SynthesizedFace face = synthesize_face(r, *in.model, in.emotion);
  const float line_h = ImGui::GetTextLineHeight();
  const double gain = settings.arrow_gain;

  // Left: frame coordinates, equal aspect, around the neutral points.
  const ImVec2 left_size(size.x * 0.5f, size.y);
  teach::Axes axes;
  const float tick_w = ImGui::CalcTextSize("-0.5").x + 10;
  axes.min = ImVec2(min.x + tick_w + 4, min.y + line_h + 8);
  axes.max = ImVec2(min.x + left_size.x - 8, min.y + size.y - 2 * line_h - 12);
  double lo_x = 1e30, hi_x = -1e30, lo_y = 1e30, hi_y = -1e30;
  for (const Vec2& p : normal) lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x), lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
  lo_x -= 0.35, hi_x += 0.35, lo_y -= 0.35, hi_y += 0.35;
  // Equal aspect: widen the range that is short for the box.
  const double box_w = axes.max.x - axes.min.x, box_h = axes.max.y - axes.min.y;
  const double per = std::max((hi_x - lo_x) / box_w, (hi_y - lo_y) / box_h);
  const double cx = (lo_x + hi_x) / 2, cy = (lo_y + hi_y) / 2;
  axes.x0 = cx - per * box_w / 2, axes.x1 = cx + per * box_w / 2;
  axes.y0 = cy - per * box_h / 2, axes.y1 = cy + per * box_h / 2;
  // Ticks every half base, on round numbers.
  const auto round_half = [](double v, bool up) { return (up ? std::ceil(v * 2) : std::floor(v * 2)) / 2; };
  const double tx0 = round_half(axes.x0, true), tx1 = round_half(axes.x1, false);
  const double ty0 = round_half(axes.y0, true), ty1 = round_half(axes.y1, false);
  teach::Axes ticks = axes;
  ticks.x0 = tx0, ticks.x1 = tx1, ticks.y0 = ty0, ticks.y1 = ty1;
  ticks.min = axes.at(tx0, ty1);
  ticks.max = axes.at(tx1, ty0);
  draw->AddRectFilled(axes.min, axes.max, IM_COL32(24, 24, 28, 255));
  teach::draw_axes(draw, ticks, static_cast<int>(std::lround((tx1 - tx0) * 2)), static_cast<int>(std::lround((ty1 - ty0) * 2)),
                   "%.1f", "%.1f", "x (base)", "");
  teach::label(draw, ImVec2(axes.min.x, min.y), ImVec2(ImGui::CalcTextSize("y (base, up the face)").x + 4, line_h + 4),
               "y (base, up the face)", IM_COL32(210, 210, 215, 255));
  const auto at = [&](Vec2 n) { return axes.at(n.x, n.y); };
  draw->AddCircle(at(Vec2(0, 0)), 4, IM_COL32(255, 255, 255, 200));
  for (std::size_t i = 0; i < normal.size(); ++i) {
    const Vec2 tip = normal[i] + gain * Vec2(d[2 * i], d[2 * i + 1]);
    const ImU32 col = teach_group_colour(schema.point(i).group);
    draw->AddCircleFilled(at(normal[i]), 2.5f, IM_COL32(200, 200, 200, 255));
    teach::arrow(draw, at(normal[i]), at(tip), col, 2.0f, 7.0f);
  }
  // The largest moves named.
  std::vector<std::size_t> order(normal.size());
  std::iota(order.begin(), order.end(), 0);
  auto len = [&](std::size_t i) { return std::hypot(d[2 * i], d[2 * i + 1]); };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return len(a) > len(b); });
  const std::string gain_text = teach::format("arrows x%.0f", gain);
  teach::tag(draw, ImVec2(axes.max.x - ImGui::CalcTextSize(gain_text.c_str()).x - 12, axes.min.y + 4), gain_text,
             IM_COL32(230, 230, 230, 255));
  // In the empty band between the eyes (y ~ 1) and the mouth (y < 0): no point lies there.
  float ly = std::max(axes.min.y + 4, axes.at(0, 0.8).y);
  for (int k = 0; k < 3; ++k) {
    const std::size_t i = order[static_cast<std::size_t>(k)];
    const std::string t = teach::format("%zu %s: (%+.3f, %+.3f)", i, schema.point(i).name.c_str(), d[2 * i], d[2 * i + 1]);
    ly += teach::tag(draw, ImVec2(axes.min.x + 4, ly), t, teach_group_colour(schema.point(i).group)).y + 2;
  }

  // Right: de-normalized on the photo (true length).
  const ImVec2 rmin(min.x + left_size.x + 10, min.y);
  const ImVec2 rsize(size.x - left_size.x - 10, size.y - 2 * line_h - 14);
  gl::OverlayScene scene;
  gl::OverlayOptions options;
  scene.points = face.points;
  scene.arrow_from = *in.neutral;
  scene.arrow_to = face.points;
  options.show_points = true;
  options.show_arrows = true;
  options.point_radius = 2.5f;
  options.line_width = 2.0f;
  photo("displacements", in, rmin, rsize, &face.moved, &scene, &options, true);
  const std::string caption = teach::format("on the photo, at true length: largest move %.1f px", face.largest_move_px);
  const std::string caption2 = teach::format("(point %zu, %s); this face's base is %.1f px", order[0],
                                             schema.point(order[0]).name.c_str(), frame.base);
  teach::label(draw, ImVec2(rmin.x, rmin.y + rsize.y + 4), ImVec2(rsize.x, line_h + 2), caption, IM_COL32(220, 220, 225, 255));
  teach::label(draw, ImVec2(rmin.x, rmin.y + rsize.y + line_h + 8), ImVec2(rsize.x, line_h + 2), caption2, IM_COL32(220, 220, 225, 255));
}

}  // namespace mien::gui
