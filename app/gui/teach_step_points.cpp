// Step 1, Points: the 30 FCPs on the face as the sliders put them, numbered, coloured
// by group, and the schema's names in a legend grouped brows / eyes / mouth.
#include <algorithm>
#include <cmath>

#include "gui/teach_charts.h"
#include "gui/teach_view.h"

namespace mien::gui {

ImU32 teach_group_colour(const std::string& group) {
  if (group == "brows") return IM_COL32(110, 230, 110, 255);
  if (group == "eyes") return IM_COL32(90, 190, 255, 255);
  return IM_COL32(255, 110, 140, 255);
}

void TeachView::draw_points(const TeachInputs& in, ImVec2 min, ImVec2 size) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const FaceRig& r = rig(in);
  const SynthesizedFace face = in.model ? synthesize_face(r, *in.model, in.emotion) : deform_face(r, *in.neutral);
  const Schema& schema = *in.schema;

  // The legend: groups in schema order, as many columns as the height needs.
  const float line_h = ImGui::GetTextLineHeight();
  const float row_h = line_h + 3;
  std::vector<std::pair<std::string, int>> rows;  // (text, point index or -1 for a heading)
  for (const std::string& g : {std::string("brows"), std::string("eyes"), std::string("mouth")}) {
    const auto members = schema.group(g);
    if (members.empty()) continue;
    rows.emplace_back(teach::format("%s (%zu)", g.c_str(), members.size()), -1);
    for (int i : members) rows.emplace_back(teach::format("%2d  %s", i, schema.point(static_cast<std::size_t>(i)).name.c_str()), i);
  }
  float text_w = 0;
  for (const auto& [t, i] : rows) text_w = std::max(text_w, ImGui::CalcTextSize(t.c_str()).x);
  const float col_w = text_w + 22;
  const int per_col = std::max(1, static_cast<int>(size.y / row_h));
  const int cols = static_cast<int>((rows.size() + static_cast<std::size_t>(per_col) - 1) / static_cast<std::size_t>(per_col));
  const float legend_w = static_cast<float>(cols) * col_w + 10;
  const ImVec2 photo_size(std::max(50.0f, size.x - legend_w), size.y);

  ImagePanel& panel = photo("points", in, min, photo_size, &face.moved, nullptr, nullptr, true);
  const ImageView& v = panel.view;
  for (std::size_t i = 0; i < face.points.size(); ++i) {
    const ImVec2 c = v.to_screen(face.points[i]);
    draw->AddCircleFilled(c, 4.5f, IM_COL32(0, 0, 0, 200));
    draw->AddCircleFilled(c, 3.2f, teach_group_colour(schema.point(i).group));
  }
  // Numbers beside the points, pushed away from the face's centre so neighbours on the
  // lips and eyelids do not cover each other.
  Vec2 centre(0, 0);
  for (const Vec2& p : face.points) centre += p;
  centre /= static_cast<double>(face.points.size());
  ImGui::SetWindowFontScale(0.85f);
  for (std::size_t i = 0; i < face.points.size(); ++i) {
    const ImVec2 c = v.to_screen(face.points[i]);
    const Vec2 d = face.points[i] - centre;
    const double len = std::max(1e-9, std::hypot(d.x, d.y));
    const std::string n = std::to_string(i);
    const ImVec2 ts = ImGui::CalcTextSize(n.c_str());
    const float reach = 9.0f + ts.x * 0.5f;
    const ImVec2 at(c.x + static_cast<float>(d.x / len) * reach, c.y + static_cast<float>(d.y / len) * (reach + 2));
    teach::tag_centred(draw, at, n, teach_group_colour(schema.point(i).group));
  }
  ImGui::SetWindowFontScale(1.0f);

  float x = min.x + photo_size.x + 10, y = min.y;
  int in_col = 0;
  for (const auto& [t, i] : rows) {
    if (in_col == per_col) {
      in_col = 0;
      x += col_w;
      y = min.y;
    }
    if (i < 0) {
      teach::label(draw, ImVec2(x, y), ImVec2(col_w - 4, row_h), t, IM_COL32(255, 255, 255, 255));
    } else {
      const ImU32 colour = teach_group_colour(schema.point(static_cast<std::size_t>(i)).group);
      draw->AddCircleFilled(ImVec2(x + 6, y + row_h / 2), 4.0f, colour);
      teach::label(draw, ImVec2(x + 16, y), ImVec2(col_w - 20, row_h), t, IM_COL32(225, 225, 230, 255));
    }
    y += row_h;
    ++in_col;
  }
}

}  // namespace mien::gui
