#include "mien/brow_limit.h"

#include <glm/geometric.hpp>

#include "mien/face_frame.h"
#include "mien/schema.h"

namespace mien {

namespace {
// FCP30 indices (docs/fcp30.md): the inner brow ends, and the points next to them that
// follow so the brow keeps its shape.
constexpr std::size_t kBrowInnerL = 4, kBrowInnerR = 5;
constexpr std::size_t kBrowFollowers[] = {3, 4, 5, 6};
}  // namespace

double brow_gap(const Shape& neutral, const Shape& points) {
  const FaceFrame frame = FaceFrame::of(neutral);
  return frame.to_normalized(points[kBrowInnerR]).x - frame.to_normalized(points[kBrowInnerL]).x;
}

Shape limit_brow_gap(const Shape& neutral, const Shape& synthesized) {
  const Schema& schema = Schema::fcp30();
  if (neutral.size() != schema.size() || synthesized.size() != neutral.size()) return synthesized;
  // The frame points never move, so one frame measures both shapes along the eye line.
  const double gap = brow_gap(neutral, neutral);
  if (gap <= 0) return synthesized;
  const double inward = gap - brow_gap(neutral, synthesized);
  const double allowed = (1 - kMinBrowGap) * gap;
  if (inward <= allowed) return synthesized;
  // The gap's loss is linear in the inner ends' motion along the eye line: scaling that
  // component by s scales the loss by s.
  const double s = allowed / inward;
  const Vec2 along = glm::normalize(neutral[static_cast<std::size_t>(schema.frame_right())] -
                                    neutral[static_cast<std::size_t>(schema.frame_left())]);
  Shape out = synthesized;
  for (std::size_t i : kBrowFollowers) {
    const Vec2 motion = synthesized[i] - neutral[i];
    out[i] = synthesized[i] - (1 - s) * glm::dot(motion, along) * along;
  }
  return out;
}

}  // namespace mien
