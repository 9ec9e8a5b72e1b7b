// The one synthesis entry point (synthesis.h).
#include <doctest/doctest.h>

#include "core/synthetic_face.h"
#include "mien/error.h"
#include "mien/model.h"
#include "mien/paths.h"
#include "mien/synthesis.h"
#include "test_common.h"

using namespace mien;

TEST_CASE("synthesis: deform_face is the face mesh (FCPs + derived points) with the given points moved") {
  const Shape neutral = test::neutral_face(400, 400);
  const FaceRig rig = build_face_rig(neutral, 400, 400, {WarpMode::triangles, true});
  REQUIRE(rig.neutral == mesh_landmarks(neutral));  // its touching lips as one
  std::vector<Vec2> derived;
  for (const DerivedPoint& p : place_derived_points(rig.neutral)) derived.push_back(p.neutral);
  REQUIRE(derived.size() == 16);
  const Mesh mesh = build_face_mesh(rig.neutral, derived, 400, 400);
  REQUIRE(rig.mesh.triangles == mesh.triangles);
  REQUIRE(rig.mesh.vertices == mesh.vertices);
  // The paper's mesh over the FCPs alone stays beside it (the smooth mode's fold limiter).
  CHECK(rig.fcp_mesh.triangles == build_face_mesh(rig.neutral, 400, 400).triangles);
  Shape moved_points = rig.neutral;
  moved_points[24].y += 7.0;  // the lower lip drops 7 px
  const SynthesizedFace face = deform_face(rig, moved_points);
  CHECK(face.derived == move_derived_points(rig.derived, rig.neutral, moved_points, rig.down));
  CHECK(face.moved == moved_vertices(mesh, moved_points, face.derived));
  CHECK(face.derived[0].y > derived[0].y + 6.0);  // the chin went down with the lip (0.95 of it)
  CHECK(face.largest_move_px == doctest::Approx(7.0));
  CHECK(face.foldovers.empty());
  CHECK_THROWS_AS(deform_face(rig, Shape(29)), DataError);
}

TEST_CASE("synthesis: synthesize_face follows the model, and all sliders at zero move nothing") {
  const auto model = load_model(asset_path("models/additive.json"));
  const Shape neutral = test::neutral_face(500, 500);
  const FaceRig rig = build_face_rig(neutral, 500, 500);
  const SynthesizedFace still = synthesize_face(rig, *model, EmotionVector{});
  CHECK(still.points == rig.neutral);
  CHECK(still.largest_move_px == 0.0);
  const SynthesizedFace happy = synthesize_face(rig, *model, EmotionVector{1, 0, 0, 0, 0, 0});
  CHECK(happy.points == model->synthesize(rig.neutral, EmotionVector{1, 0, 0, 0, 0, 0}));
  CHECK(happy.largest_move_px > 1.0);
}

TEST_CASE("synthesis: composite_layer blends straight alpha with GL's 8-bit rounding") {
  Image dst(4, 2, 3, 100);
  ImageLayer layer{Image(2, 1, 4, 0), 1, 1};
  layer.rgba.at(0, 0, 0) = 200; layer.rgba.at(0, 0, 1) = 0; layer.rgba.at(0, 0, 2) = 255; layer.rgba.at(0, 0, 3) = 128;
  layer.rgba.at(1, 0, 0) = 10;  layer.rgba.at(1, 0, 3) = 255;
  composite_layer(dst, layer);
  // round(200*128/255) + round(100*127/255) = 100 + 50; round(0) + 50 = 50
  CHECK(dst.at(1, 1, 0) == 150);
  CHECK(dst.at(1, 1, 1) == 50);
  CHECK(dst.at(1, 1, 2) == 178);  // 128 + 50
  CHECK(dst.at(2, 1, 0) == 10);   // opaque: the layer's value exactly
  CHECK(dst.at(0, 1, 0) == 100);  // outside the layer: untouched
  CHECK(dst.at(1, 0, 0) == 100);
  ImageLayer off_image{Image(3, 3, 4, 255), 3, 1};  // hangs over the right edge: clipped, no crash
  composite_layer(dst, off_image);
  CHECK(dst.at(3, 1, 0) == 255);
}

TEST_CASE("synthesis: warp modes by name") {
  CHECK(parse_warp_mode("triangles") == WarpMode::triangles);
  CHECK(parse_warp_mode("smooth") == WarpMode::smooth);
  CHECK(warp_mode_name(WarpMode::smooth) == "smooth");
  CHECK_THROWS_WITH_AS(parse_warp_mode("bilinear"), doctest::Contains("triangles or smooth"), UsageError);
}
