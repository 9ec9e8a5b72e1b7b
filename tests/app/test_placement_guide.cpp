// The geometry that helps placing points where they crowd (placement_guide.h) and the
// status bar's text fitting (text_fit.h): no window, no ImGui.
#include <cmath>

#include "gui/placement_guide.h"
#include "gui/text_fit.h"
#include "mien/annotation.h"
#include "mien/paths.h"
#include "mien/defaults.h"
#include "test_common.h"

using namespace mien;
using namespace mien::gui;

namespace {

/// Every byte 7 points wide (a monospace font's advance).
float mono(std::string_view s) { return 7.0f * static_cast<float>(s.size()); }

double worst(const Shape& a, const Shape& b, std::size_t from, std::size_t to) {
  double w = 0.0;
  for (std::size_t i = from; i < to; ++i) w = std::max(w, glm::length(a[i] - b[i]));
  return w;
}

}  // namespace

TEST_CASE("elide_to_width: a text that fits is kept, a longer one is cut and ends in ...") {
  CHECK(elide_to_width("saved face.fcp.json", 7.0f * 19, mono) == "saved face.fcp.json");
  CHECK(elide_to_width("saved face.fcp.json", 7.0f * 10, mono) == "saved f...");
  CHECK(mono(elide_to_width("saved face.fcp.json", 7.0f * 10 + 3, mono)) <= 7.0f * 10 + 3);
  CHECK(elide_to_width("saved", 7.0f * 3, mono) == "...");
  CHECK(elide_to_width("saved", 7.0f * 2, mono).empty());
  // Never inside a UTF-8 character: "é" is two bytes, the cut goes before it.
  CHECK(elide_to_width("ab\xc3\xa9" "cdef", 7.0f * 6, mono) == "ab...");
}

TEST_CASE("predict_points: a similarity of the template is recovered exactly from two or more points") {
  Shape templ;
  for (int i = 0; i < 30; ++i) templ.push_back(Vec2(std::cos(i * 0.7) * 0.4 + 0.5, std::sin(i * 1.3) * 0.3 + 0.5));
  const double s = 310.0, a = 0.2;  // scale, rotation (radians), then a shift
  Shape truth;
  for (const Vec2& t : templ)
    truth.push_back(Vec2(s * (std::cos(a) * t.x - std::sin(a) * t.y) + 120.0, s * (std::sin(a) * t.x + std::cos(a) * t.y) + 45.0));
  const Shape placed(truth.begin(), truth.begin() + 18);
  const Shape predicted = predict_points(templ, placed);
  REQUIRE(predicted.size() == 30);
  CHECK(worst(predicted, truth, 0, 30) < 1e-9);  // float rounding of a closed-form fit only
  CHECK(predict_points(templ, Shape(truth.begin(), truth.begin() + 1)).empty());
  CHECK(predict_points(templ, Shape{Vec2(3, 3), Vec2(3, 3)}).empty());  // the placed points coincide: no scale
}

// The bundled face's own template predicts its mouth from its brows and eyes within a
// few pixels, and at the app's fit zoom the mouth is crowded while a brow is not.
TEST_CASE("crowded_region: the bundled face's mouth is crowded at fit zoom, its brows are not") {
  const Annotation face = read_annotation(asset_path(kDefaultFacePoints));
  const Schema& schema = Schema::fcp30();
  REQUIRE(face.points.size() == 30);
  // The template: the same face scaled into [0,1]^2 (as the app's schematic).
  Shape templ;
  for (const Vec2& p : face.points) templ.push_back(p / 700.0);
  const Shape placed(face.points.begin(), face.points.begin() + 18);
  const Shape predicted = predict_points(templ, placed);
  REQUIRE(predicted.size() == 30);
  CHECK(worst(predicted, face.points, 18, 30) < 1e-6);  // its own template: exact

  const double fit_scale = 1.0;  // a 675 px photo in the 1280x800 window's image area
  const auto mouth = crowded_region(schema, placed, predicted, 18, fit_scale, 14.0);
  REQUIRE(mouth.has_value());
  for (int i = 18; i < 30; ++i) {  // the box holds the whole mouth
    CHECK(face.points[static_cast<std::size_t>(i)].x > mouth->min.x);
    CHECK(face.points[static_cast<std::size_t>(i)].x < mouth->max.x);
    CHECK(face.points[static_cast<std::size_t>(i)].y > mouth->min.y);
    CHECK(face.points[static_cast<std::size_t>(i)].y < mouth->max.y);
  }
  CHECK(mouth->max.x - mouth->min.x < 200.0);  // and not much more: a zoom of 3x or so
  CHECK_FALSE(crowded_region(schema, {}, Shape(face.points.begin(), face.points.end()), 0, fit_scale, 14.0));
  // Zoomed in 4x, the mouth is no longer crowded.
  CHECK_FALSE(crowded_region(schema, placed, predicted, 18, 4.0, 14.0));
  CHECK_FALSE(crowded_region(schema, placed, predicted, 30, fit_scale, 14.0));
}

TEST_CASE("label_position: the label goes to the side of the cursor with the fewest points") {
  const Vec2 cursor(100, 100), size(80, 14);
  CHECK(label_position(cursor, size, {}, 10) == Vec2(110, 110));  // bottom-right by default
  // Points below-right and above-right of the cursor: the label goes left.
  const std::vector<Vec2> right = {Vec2(130, 115), Vec2(150, 118), Vec2(140, 80)};
  const Vec2 p = label_position(cursor, size, right, 10);
  CHECK(p.x + size.x <= cursor.x - 10 + 1e-9);
  // Never over the cursor itself.
  for (const auto& pts : {std::vector<Vec2>{}, right}) {
    const Vec2 q = label_position(cursor, size, pts, 10);
    CHECK_FALSE((cursor.x >= q.x && cursor.x <= q.x + size.x && cursor.y >= q.y && cursor.y <= q.y + size.y));
  }
}
