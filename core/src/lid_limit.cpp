#include "mien/lid_limit.h"

#include "mien/face_frame.h"
#include "mien/schema.h"

namespace mien {

namespace {
// FCP30 indices (docs/fcp30.md): each eye's top and bottom lid points.
constexpr int kLids[2][2] = {{11, 13}, {15, 17}};
}  // namespace

Shape limit_lid_closure(const Shape& neutral, const Shape& synthesized) {
  const Schema& schema = Schema::fcp30();
  if (neutral.size() != schema.size() || synthesized.size() != neutral.size()) return synthesized;
  // The frame points never move, so one frame measures both shapes along the face's up.
  const FaceFrame frame = FaceFrame::of(neutral);
  Shape out = synthesized;
  for (const auto& lids : kLids) {
    const auto top = static_cast<std::size_t>(lids[0]), bottom = static_cast<std::size_t>(lids[1]);
    const double open = frame.to_normalized(neutral[top]).y - frame.to_normalized(neutral[bottom]).y;
    if (open <= 0) continue;
    const double closure =
        open - (frame.to_normalized(synthesized[top]).y - frame.to_normalized(synthesized[bottom]).y);
    const double allowed = kMaxLidClosure * open;
    if (closure <= allowed) continue;
    // The closure is linear in the lids' motion: scaling both by s scales it by s.
    const double s = allowed / closure;
    for (std::size_t i : {top, bottom}) out[i] = neutral[i] + s * (synthesized[i] - neutral[i]);
  }
  return out;
}

}  // namespace mien
