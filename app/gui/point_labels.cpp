#include "gui/point_labels.h"

#include <algorithm>
#include <string>

namespace mien::gui {

std::vector<std::pair<int, int>> display_contours(const Schema& schema) {
  std::vector<std::pair<int, int>> edges = schema.contour_edges();
  auto add = [&edges](int a, int b) {
    if (a < 0 || b < 0 || a == b) return;
    const std::pair<int, int> e(std::min(a, b), std::max(a, b));
    for (const auto& f : edges)
      if (std::min(f.first, f.second) == e.first && std::max(f.first, f.second) == e.second) return;
    edges.push_back(e);
  };
  auto chain = [&](std::initializer_list<const char*> names, bool closed) {
    std::vector<int> ids;
    for (const char* n : names) ids.push_back(schema.index_of(n));
    for (std::size_t i = 0; i + 1 < ids.size(); ++i) add(ids[i], ids[i + 1]);
    if (closed && ids.size() > 2) add(ids.back(), ids.front());
  };
  for (const char* side : {"L", "R"}) {
    const std::string b = std::string("brow.") + side + ".", e = std::string("eye.") + side + ".";
    chain({(b + "outer").c_str(), (b + "outer_mid").c_str(), (b + "mid").c_str(), (b + "inner_mid").c_str(),
           (b + "inner").c_str()},
          false);
    chain({(e + "outer").c_str(), (e + "top").c_str(), (e + "inner").c_str(), (e + "bottom").c_str()}, true);
  }
  return edges;
}

void draw_point_labels(ImDrawList* draw, const ImageView& view, const Schema& schema, const Shape& points,
                       const PointLabelOptions& options) {
  if (!options.numbers && !options.contours) return;
  const ImVec2 vmax(view.viewport_min.x + view.viewport_size.x, view.viewport_min.y + view.viewport_size.y);
  draw->PushClipRect(view.viewport_min, vmax, true);
  const int n = static_cast<int>(points.size());
  if (options.contours)
    for (const auto& [a, b] : display_contours(schema))
      if (a < n && b < n)
        draw->AddLine(view.to_screen(points[static_cast<std::size_t>(a)]), view.to_screen(points[static_cast<std::size_t>(b)]),
                      IM_COL32(255, 230, 120, 200), 1.5f);
  if (options.numbers)
    for (int i = 0; i < n; ++i) {
      const ImVec2 p = view.to_screen(points[static_cast<std::size_t>(i)]);
      const std::string label = std::to_string(i);
      const ImVec2 at(p.x + 5, p.y - 15);
      const ImVec2 size = ImGui::CalcTextSize(label.c_str());
      draw->AddRectFilled(ImVec2(at.x - 1, at.y), ImVec2(at.x + size.x + 1, at.y + size.y), IM_COL32(0, 0, 0, 150), 2.0f);
      draw->AddText(at, IM_COL32(255, 255, 255, 255), label.c_str());
    }
  draw->PopClipRect();
}

}  // namespace mien::gui
