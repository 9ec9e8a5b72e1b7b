#include "mien/jaw_limit.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "mien/face_frame.h"
#include "mien/schema.h"
#include "soft_limit.h"

namespace mien {

namespace {
// FCP30 indices (docs/fcp30.md): the lower lip's centre, whose drop is measured, and the
// lower lip's points that drop with it.
constexpr std::size_t kLowerLipMid = 24;
constexpr std::size_t kLowerLip[] = {23, 24, 25, 29};
}  // namespace

double limited_jaw_drop(double d) { return detail::soft_limit(d, kJawKnee, kMaxJawDrop); }

double jaw_drop(const Shape& neutral, const Shape& points) {
  const FaceFrame frame = FaceFrame::of(neutral);
  return frame.to_normalized(neutral[kLowerLipMid]).y - frame.to_normalized(points[kLowerLipMid]).y;
}

Shape limit_jaw_drop(const Shape& neutral, const Shape& synthesized) {
  const Schema& schema = Schema::fcp30();
  if (neutral.size() != schema.size() || synthesized.size() != neutral.size()) return synthesized;
  // The frame points never move, so one frame measures both shapes along the face's up.
  const double drop = jaw_drop(neutral, synthesized);
  if (drop <= kJawKnee) return synthesized;
  // The drop is linear in the lower lip's vertical motion: scaling that component by s
  // scales the drop by s.
  const double s = limited_jaw_drop(drop) / drop;
  const Vec2 along = glm::normalize(neutral[static_cast<std::size_t>(schema.frame_right())] -
                                    neutral[static_cast<std::size_t>(schema.frame_left())]);
  const Vec2 up{along.y, -along.x};  // pixels (y down): the eye line turned to the face's up
  Shape out = synthesized;
  for (std::size_t i : kLowerLip) {
    const Vec2 motion = synthesized[i] - neutral[i];
    out[i] = synthesized[i] - (1 - s) * glm::dot(motion, up) * up;
  }
  return out;
}

}  // namespace mien
