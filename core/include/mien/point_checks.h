#pragma once
// Checks that a face's points can be warped, shared by every front end (the CLI's
// commands and the app): points that lie far outside their photo (the annotation of
// another photo, or x and y swapped) and points that coincide (a collapsed triangle
// would tear the image). Each throws FileError naming the points' file and the point.

#include <string>

#include "mien/image.h"
#include "mien/types.h"

namespace mien {

/// How far outside the image a point may lie, as a fraction of the image's longer side.
/// A face's FCPs sit on the face; a bare warp's points may reach past the border.
inline constexpr double kFaceMargin = 0.02;
inline constexpr double kWarpMargin = 0.5;

/// FileError naming `points_path` and the first point that lies more than
/// `margin_fraction` of the image size outside `image`.
void check_points_fit(const Shape& points, const Image& image, const std::string& points_path,
                      double margin_fraction = kFaceMargin);
/// The same for a photo known by its size only (its header read, its pixels still loading).
void check_points_fit(const Shape& points, int width, int height, const std::string& points_path,
                      double margin_fraction = kFaceMargin);

/// FileError naming `points_path` and both indices when two points coincide (within
/// 1e-6 px): a mesh over them would have a collapsed triangle and tear the image.
/// On an FCP30 face the inner lip points (lip.inner.*) may touch: a closed mouth.
void check_distinct_points(const Shape& points, const std::string& points_path);

}  // namespace mien
