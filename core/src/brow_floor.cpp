#include "mien/brow_floor.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "mien/face_frame.h"
#include "mien/schema.h"
#include "soft_limit.h"

namespace mien {

namespace {
// FCP30 indices (docs/fcp30.md): the brows (0-4 over the image-left eye, 5-9 over the
// image-right one) and each eye's outer corner, top and inner corner. The outer ends (0,
// 9) lie beside the eye, over the orbit's lateral rim, not over the lid: not held.
constexpr int kFirstBrow = 1, kLastBrow = 8;
constexpr std::array<std::array<int, 3>, 2> kUpperLids = {{{10, 11, 12}, {16, 15, 14}}};

/// The upper lid line's height at x (normalized): piecewise linear through the three
/// lid points, held level beyond the outermost ones.
double lid_height(const std::array<Vec2, 3>& lid, double x) {
  std::array<Vec2, 3> p = lid;
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) { return a.x < b.x; });
  if (x <= p[0].x) return p[0].y;
  for (std::size_t k = 0; k + 1 < p.size(); ++k)
    if (x <= p[k + 1].x) {
      const double span = p[k + 1].x - p[k].x;
      const double t = span > 0 ? (x - p[k].x) / span : 0.5;
      return p[k].y + t * (p[k + 1].y - p[k].y);
    }
  return p[2].y;
}

double clearance_in(const FaceFrame& frame, const Shape& neutral, const Shape& points, int i) {
  const auto& ids = kUpperLids[i <= 4 ? 0 : 1];
  std::array<Vec2, 3> lid;
  for (std::size_t k = 0; k < 3; ++k) lid[k] = frame.to_normalized(neutral[static_cast<std::size_t>(ids[k])]);
  const Vec2 brow = frame.to_normalized(points[static_cast<std::size_t>(i)]);
  return brow.y - lid_height(lid, brow.x);
}
}  // namespace

double limited_brow_clearance(double clearance, double knee, double floor) {
  return detail::soft_limit(clearance, knee, floor);
}

double brow_clearance(const Shape& neutral, const Shape& points, int i) {
  return clearance_in(FaceFrame::of(neutral), neutral, points, i);
}

Shape limit_brow_descent(const Shape& neutral, const Shape& synthesized) {
  const Schema& schema = Schema::fcp30();
  if (neutral.size() != schema.size() || synthesized.size() != neutral.size()) return synthesized;
  // The frame points never move, so one frame measures both shapes along the face's up.
  const FaceFrame frame = FaceFrame::of(neutral);
  Shape out = synthesized;
  for (int i = kFirstBrow; i <= kLastBrow; ++i) {
    const double c = clearance_in(frame, neutral, synthesized, i);
    const double c0 = clearance_in(frame, neutral, neutral, i);
    const double knee = std::min(kBrowKnee, c0);
    if (c >= knee || knee <= 0) continue;
    const double floor = kBrowFloor * knee / kBrowKnee;
    Vec2 n = frame.to_normalized(synthesized[static_cast<std::size_t>(i)]);
    n.y += limited_brow_clearance(c, knee, floor) - c;
    out[static_cast<std::size_t>(i)] = frame.from_normalized(n);
  }
  return out;
}

}  // namespace mien
