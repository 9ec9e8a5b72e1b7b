#pragma once
// Keeps a synthesized face from turning inside out. A model adds the same normalized
// displacement to every face, but faces differ: a thin upper lip (0.04 base on one
// London face, 0.17 typically) cannot be pressed thinner by an angry mouth's 0.07, and a
// mouth corner that sits on the line of the upper lip turns its triangle over as soon
// as it is pulled down. Real lips thin but do not pass through each other, so the
// synthesized FCPs are limited the same way: each group of points (the schema's brows,
// eyes, mouth) moves by s * (synthesized - neutral) with the largest s <= 1 that leaves
// every triangle of the face mesh turned the right way with at least kKeptArea of its
// neutral area. On most faces s = 1 and nothing changes (docs/evaluation.md gives how
// often it engages on the London faces).

#include <vector>

#include "mien/derived_points.h"
#include "mien/mesh.h"
#include "mien/types.h"

namespace mien {

/// The share of its neutral signed area every triangle of the face mesh keeps at least.
/// Triangles flat in the neutral (the touching inner lips of mesh_landmarks) must not
/// turn negative: the inner lower lip must not rise past the inner upper one.
inline constexpr double kKeptArea = 0.05;

/// `synthesized` (pixels, FCP30 order) with each schema group's motion from `neutral`
/// scaled down as little as needed (bisection to 1e-4 of the motion) so that `mesh`
/// (build_face_mesh on `neutral`, as FaceRig::fcp_mesh) keeps every triangle as above. Points
/// that do not move come back bit for bit; a shape that keeps every triangle comes back
/// unchanged. Shapes other than FCP30 come back unchanged.
Shape limit_folds(const Mesh& mesh, const Shape& neutral, const Shape& synthesized);

/// The same for a mesh with derived points (Mesh::derived_count, the triangle mode's
/// warp mesh): they move with the FCPs by `derived`'s rule (move_derived_points with the
/// face's `down`), so their triangles are kept too. The rule is positively homogeneous,
/// so scaling a group's FCP motion scales the derived motion it causes alike.
Shape limit_folds(const Mesh& mesh, const Shape& neutral, const Shape& synthesized,
                  const std::vector<DerivedPoint>& derived, Vec2 down);

/// True when moving the mesh's landmarks to `points` keeps every triangle as above.
bool keeps_triangles(const Mesh& mesh, const Shape& neutral, const Shape& points);

}  // namespace mien
