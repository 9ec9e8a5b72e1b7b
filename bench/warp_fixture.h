#pragma once
// The warp benchmarks' common input: an N x N RGB test picture, the FCP30 face mesh of
// a synthetic face scaled to the image (90 triangles, or the smooth warp's dense mesh),
// and the same face smiling. Shared by mien_bench_core and mien_bench_opencv so both
// time identical inputs.

#include <vector>

#include "mien/image.h"
#include "mien/mesh.h"
#include "mien/synthesis.h"
#include "../tests/core/synthetic_face.h"

namespace mien::bench {

struct WarpInput {
  Image source;
  Mesh mesh;                ///< triangulated on the neutral face
  std::vector<Vec2> from;   ///< neutral vertices (source pixels)
  std::vector<Vec2> to;     ///< smiling vertices (destination pixels)
};

/// smile_strength 1.5: a broad smile (mouth corners ~2.7% of the image side up and out).
inline WarpInput face_warp_input(int size, double smile_strength = 1.5) {
  WarpInput in;
  in.source = test::test_picture(size, size, 3);
  in.mesh = build_face_mesh(test::neutral_face(size, size), size, size);
  in.from = in.mesh.vertices;
  in.to = moved_vertices(in.mesh, test::smiling_face(size, size, smile_strength));
  return in;
}

/// The same face and smile on the smooth warp's dense mesh (WarpMode::smooth).
inline WarpInput smooth_warp_input(int size, double smile_strength = 1.5) {
  WarpInput in;
  in.source = test::test_picture(size, size, 3);
  const FaceRig rig = build_face_rig(test::neutral_face(size, size), size, size, {WarpMode::smooth, true});
  in.mesh = rig.mesh;
  in.from = rig.mesh.vertices;
  in.to = deform_face(rig, test::smiling_face(size, size, smile_strength)).moved;
  return in;
}

/// Every vertex (anchors included) moved by a small rotation and shift, so no triangle
/// can be copied: the warper's raw sampling speed.
inline WarpInput moving_warp_input(int size) {
  WarpInput in = face_warp_input(size);
  const double c = 0.9986, s = 0.0523, half = size / 2.0;  // 3 degrees about the centre
  for (Vec2& p : in.to) {
    const Vec2 d = p - Vec2{half, half};
    p = Vec2{half + c * d.x - s * d.y + 1.3, half + s * d.x + c * d.y - 0.7};
  }
  return in;
}

}  // namespace mien::bench
