// The point checks every front end runs before warping (point_checks.h): points that
// lie outside their photo and points that coincide, each refused naming file and point.
#include <cmath>

#include <doctest/doctest.h>

#include "mien/error.h"
#include "mien/point_checks.h"
#include "core/synthetic_face.h"

using namespace mien;

TEST_CASE("check_points_fit: inside the margin passes, the first point past it is named") {
  const Image image(100, 50, 1);
  // A face's margin: 2% of the longer side = 2 px around the image.
  CHECK_NOTHROW(check_points_fit({{0, 0}, {100, 50}, {-2, -2}, {102, 52}}, image, "a.json"));
  CHECK_THROWS_WITH_AS((check_points_fit({{10, 10}, {102.5, 10}}, image, "a.json")),
                       "a.json: point 1 (102.500000, 10.000000) lies outside the 100x50 image: is this the "
                       "annotation of another photo?",
                       FileError);
  CHECK_THROWS_AS((check_points_fit({{10, -2.5}}, image, "a.json")), FileError);
  // A bare warp's margin: half the longer side.
  CHECK_NOTHROW(check_points_fit({{-50, 100}}, image, "b.pts", kWarpMargin));
  CHECK_THROWS_AS((check_points_fit({{-50.5, 0}}, image, "b.pts", kWarpMargin)), FileError);
  // A non-finite coordinate never "fits".
  CHECK_THROWS_AS((check_points_fit({{std::nan(""), 1}}, image, "c.json")), FileError);
}

TEST_CASE("check_distinct_points: two points closer than 1e-6 px are named, both indices") {
  CHECK_NOTHROW(check_distinct_points({{1, 1}, {1, 1.00001}, {2, 2}}, "a.pts"));
  CHECK_THROWS_WITH_AS((check_distinct_points({{1, 1}, {5, 5}, {1 + 1e-7, 1}}, "a.pts")),
                       "a.pts: points 0 and 2 coincide: a mesh over them would tear the image", FileError);
}

TEST_CASE("check_distinct_points: a closed mouth's inner lip points may touch, nothing else on a face") {
  // London 008's dlib points put lip.inner.upper (27) and lip.inner.lower (29) on one
  // pixel: a closed mouth, which the mesh and the rig handle.
  Shape face = test::neutral_face(400, 400);
  face[29] = face[27];
  CHECK_NOTHROW(check_distinct_points(face, "008.json"));
  face[28] = face[27];
  CHECK_NOTHROW(check_distinct_points(face, "008.json"));
  // An eye corner on a brow point is still an annotation error.
  face[12] = face[4];
  CHECK_THROWS_WITH_AS(check_distinct_points(face, "bad.json"),
                       "bad.json: points 4 and 12 coincide: a mesh over them would tear the image", FileError);
  // A bare point set (not 30 points) has no lips: every pair is checked.
  CHECK_THROWS_AS((check_distinct_points({{1, 1}, {1, 1}}, "b.pts")), FileError);
}
