#include "gui/placement_guide.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mien::gui {

Shape predict_points(const Shape& templ, const Shape& placed) {
  const std::size_t n = placed.size();
  if (n < 2 || templ.size() < n) return {};
  // Similarity p = a*t + b*perp(t) + c (complex multiplication), least squares (Umeyama
  // without reflection): centre both sets, then a, b from the cross sums.
  Vec2 ct(0, 0), cp(0, 0);
  for (std::size_t i = 0; i < n; ++i) {
    ct += templ[i];
    cp += placed[i];
  }
  ct /= static_cast<double>(n);
  cp /= static_cast<double>(n);
  double sxx = 0.0, a_num = 0.0, b_num = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 t = templ[i] - ct, p = placed[i] - cp;
    sxx += t.x * t.x + t.y * t.y;
    a_num += t.x * p.x + t.y * p.y;
    b_num += t.x * p.y - t.y * p.x;
  }
  if (sxx <= 1e-12) return {};
  const double a = a_num / sxx, b = b_num / sxx;
  if (std::hypot(a, b) <= 1e-12) return {};
  Shape out;
  out.reserve(templ.size());
  for (const Vec2& q : templ) {
    const Vec2 t = q - ct;
    out.push_back(cp + Vec2(a * t.x - b * t.y, b * t.x + a * t.y));
  }
  return out;
}

std::optional<Box> crowded_region(const Schema& schema, const Shape& placed, const Shape& predicted, int next,
                                  double scale, double min_spacing, double margin) {
  if (next < 0 || static_cast<std::size_t>(next) >= schema.size()) return std::nullopt;
  auto where = [&](int i) -> std::optional<Vec2> {
    const auto k = static_cast<std::size_t>(i);
    if (k < placed.size()) return placed[k];
    if (k < predicted.size()) return predicted[k];
    return std::nullopt;
  };
  const auto at = where(next);
  if (!at) return std::nullopt;
  const std::vector<int> group = schema.group(schema.point(static_cast<std::size_t>(next)).group);
  double nearest = std::numeric_limits<double>::infinity();
  Box box{*at, *at};
  for (int i : group) {
    const auto p = where(i);
    if (!p) continue;
    box.min = glm::min(box.min, *p);
    box.max = glm::max(box.max, *p);
    if (i != next) nearest = std::min(nearest, glm::length(*p - *at));
  }
  if (!(nearest * scale < min_spacing)) return std::nullopt;
  const Vec2 grow = (box.max - box.min) * margin + Vec2(2.0, 2.0);  // a point's own size when the box is flat
  box.min -= grow;
  box.max += grow;
  return box;
}

Vec2 label_position(Vec2 cursor, Vec2 size, const std::vector<Vec2>& points, double gap) {
  const Vec2 candidates[4] = {
      cursor + Vec2(gap, gap),                          // bottom-right
      cursor + Vec2(gap, -gap - size.y),                // top-right
      cursor + Vec2(-gap - size.x, gap),                // bottom-left
      cursor + Vec2(-gap - size.x, -gap - size.y),      // top-left
  };
  int best = 0;
  int best_count = std::numeric_limits<int>::max();
  for (int c = 0; c < 4; ++c) {
    const Vec2 lo = candidates[c] - Vec2(gap, gap), hi = candidates[c] + size + Vec2(gap, gap);
    int count = 0;
    for (const Vec2& p : points)
      if (p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y) ++count;
    if (count < best_count) {
      best_count = count;
      best = c;
    }
  }
  return candidates[best];
}

}  // namespace mien::gui
