// GPU against CPU for the smooth warp's dense mesh (WarpMode::smooth), with the same bar
// as the triangle mode (test_gl_warp.cpp): inside the warped area at least 99.9% of the
// pixels within 1 level per channel and none more than 2 apart; outside it, equal.
// The dense mesh has ~100x the triangles of the paper's, so shared edges (where the
// fill rule decides) are ~100x more frequent: this is the case that would show a
// disagreement of the two rasterizers.
#include <doctest/doctest.h>

#include <algorithm>
#include <iomanip>

#include "gl/headless_warp.h"
#include "gl_test_support.h"
#include "mien/annotation.h"
#include "mien/face_set.h"
#include "mien/model.h"
#include "mien/paths.h"
#include "mien/synthesis.h"
#include "mien/warp.h"

namespace mien::gl {
namespace {

void check_smooth_parity(const std::string& name, const Image& photo, const FaceRig& rig, const SynthesizedFace& face,
                         test::Parity& total) {
  const Image cpu = warp_image(photo, rig.mesh.vertices, face.moved, rig.mesh.triangles);
  const Image gpu = warp_image_headless(photo, rig.mesh.vertices, face.moved, rig.mesh.triangles);
  const test::Parity p = test::measure_parity(gpu, cpu, rig.mesh.vertices, face.moved, rig.mesh.triangles);
  INFO(name << ": warped " << p.inside << " px, within 1: " << p.percent_within_one() << "%, >1: " << p.over_one
            << ", max " << p.max_difference << ", outside unequal " << p.outside_unequal);
  if (p.percent_within_one() < 99.9 || p.max_difference > 2 || p.outside_unequal != 0) {
    const auto dir = mien::test::temp_dir("gl-smooth-parity");
    save_png(dir / (name + "-gpu.png"), gpu);
    save_png(dir / (name + "-cpu.png"), cpu);
    MESSAGE("parity failed; images in " << dir.string());
  }
  CHECK(p.percent_within_one() >= 99.9);
  CHECK(p.max_difference <= 2);
  CHECK(p.outside_unequal == 0);
  CHECK(p.inside > 0);
  total.inside += p.inside;
  total.within_one += p.within_one;
  total.exact += p.exact;
  total.over_one += p.over_one;
  total.max_difference = std::max(total.max_difference, p.max_difference);
}

void report(const std::string& what, const test::Parity& t) {
  MESSAGE(std::setprecision(6) << what << ": warped pixels " << t.inside << ", exactly equal "
                               << 100.0 * static_cast<double>(t.exact) / static_cast<double>(t.inside)
                               << "%, within 1 level " << t.percent_within_one() << "%, more than 1: " << t.over_one
                               << ", max difference " << t.max_difference);
}

}  // namespace

TEST_CASE("GL smooth warp matches the CPU warper on the bundled face (model expressions)") {
  test::context();
  const Image photo = load_image(mien::test::assets() / "faces" / "astronaut.png");
  const Annotation face = read_annotation(mien::test::assets() / "faces" / "astronaut.fcp.json");
  const auto model = load_model(asset_path("models/additive.json"));
  const FaceRig rig = build_face_rig(face.points, photo.width, photo.height, {WarpMode::smooth, true});
  test::Parity total;
  const std::pair<const char*, EmotionVector> expressions[] = {
      {"surprised", {0, 0, 0, 0, 1, 0}}, {"fear", {0, 0, 0, 1, 0, 0}}, {"happy", {1, 0, 0, 0, 0, 0}},
      {"angry-disgusted", {0, 0, 0.8, 0, 0, 0.6}}, {"surprised-2", {0, 0, 0, 0, 2, 0}}};
  for (const auto& [name, emotion] : expressions) {
    CAPTURE(name);
    check_smooth_parity(std::string("astronaut-") + name, photo, rig, synthesize_face(rig, *model, emotion), total);
  }
  report("smooth warp, bundled face", total);
}

TEST_CASE("GL smooth warp matches the CPU warper on the London faces (neutral -> smile, dlib)") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  test::context();
  const FaceSet london = FaceSet::load(*data / "london");
  const auto pairs = london.pairs("dlib");
  REQUIRE(pairs.size() >= 10);
  test::Parity total;
  // Every seventh subject keeps the test under a few seconds; all of them pass too.
  for (std::size_t k = 0; k < pairs.size(); k += 7) {
    const FacePair& pair = pairs[k];
    const Image photo = load_image(london.image_path(*pair.neutral));
    const FaceRig rig = build_face_rig(pair.neutral->points, photo.width, photo.height, {WarpMode::smooth, true});
    check_smooth_parity("london-" + pair.neutral->subject, photo, rig, deform_face(rig, pair.expressive->points),
                        total);
  }
  report("smooth warp, London smiles", total);
}

}  // namespace mien::gl
