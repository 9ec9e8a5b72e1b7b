// The in-memory parsers (parse_annotation, parse_point_file, parse_training_set,
// parse_model, parse_triangles, decode_image, Schema::parse) are what the file readers
// call after reading the file, and what the fuzz targets call: same results, same
// errors naming the same file and field.
#include <doctest/doctest.h>

#include <functional>
#include <string>

#include "mien/annotation.h"
#include "mien/error.h"
#include "mien/image.h"
#include "mien/mesh.h"
#include "mien/model.h"
#include "mien/paths.h"
#include "mien/schema.h"
#include "mien/training_set.h"

namespace fs = std::filesystem;

namespace {

const fs::path kFuzzCorpus = fs::path(MIEN_TEST_SOURCE_DIR) / "tests/fuzz/corpus";

std::string error_message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const mien::Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("parse_* from memory gives what the file readers give") {
  const fs::path annotation = mien::asset_path("faces/astronaut.fcp.json");
  const mien::Annotation a = mien::read_annotation(annotation);
  const mien::Annotation b = mien::parse_annotation(mien::read_file(annotation), annotation);
  CHECK(a.points == b.points);
  CHECK(a.image == b.image);
  CHECK(a.points.size() == 30);

  for (const char* name : {"annotation_pts/astronaut.pts", "annotation_tem/london_001.tem"}) {
    const fs::path p = kFuzzCorpus / name;
    const mien::PointSet file = mien::read_point_file(p);
    const mien::PointSet memory = mien::parse_point_file(mien::read_file(p), p);
    CHECK(file.points == memory.points);
    CHECK(file.layout == memory.layout);
    CHECK_FALSE(file.points.empty());
  }

  const fs::path model = mien::asset_path("models/rbn1.json");
  const auto m1 = mien::load_model(model);
  const auto m2 = mien::parse_model(mien::read_file(model), model.string());
  mien::EmotionVector e{};
  e[0] = 0.7;
  CHECK(m1->displacement_vector(e) == m2->displacement_vector(e));

  const fs::path set = mien::asset_path("training/default.json");
  const auto s1 = mien::read_training_set(set).training_samples();
  const auto s2 = mien::parse_training_set(mien::read_file(set), set).training_samples();
  REQUIRE(s1.size() == s2.size());
  CHECK(s1.front().displacement == s2.front().displacement);

  const fs::path png = mien::asset_path("faces/astronaut.png");
  const mien::Image i1 = mien::load_image(png, 3);
  const mien::Image i2 = mien::decode_image(mien::read_file(png), png.string(), 3);
  CHECK(i1.width == i2.width);
  CHECK(i1.pixels == i2.pixels);

  const fs::path schema = mien::asset_path("fcp30.json");
  CHECK(mien::Schema::parse(mien::read_file(schema), schema.string()).size() == mien::Schema::load(schema).size());

  CHECK(mien::parse_triangles("0 1 2\n# c\n2 3 1\n", "t.txt", 4).size() == 2);
}

TEST_CASE("parse_* from memory: errors name the given file and the field") {
  CHECK(error_message_of([] { (void)mien::parse_annotation("{\"format\": \"mien-annotation\", \"version\": 4294967297}", "a/b.json"); })
            .rfind("a/b.json: ", 0) == 0);
  const std::string pts = error_message_of([] { (void)mien::parse_point_file("version: 1\nn_points: 2\n{\n1 2\n}\n", "x.pts"); });
  CHECK(pts.rfind("x.pts: ", 0) == 0);
  CHECK(error_message_of([] { (void)mien::parse_point_file("1 2", "x.txt"); }).find("unknown point file extension '.txt'") !=
        std::string::npos);
  const std::string model = error_message_of([] { (void)mien::parse_model("[[[[", "m.json"); });
  CHECK(model.rfind("m.json: ", 0) == 0);
  // The nesting limit is checked on the text, as for a file.
  const std::string deep = error_message_of([] { (void)mien::parse_model(std::string(100000, '['), "deep.json"); });
  CHECK(deep.find("deep.json") == 0);
  CHECK(deep.find("nest") != std::string::npos);
  CHECK(error_message_of([] { (void)mien::parse_triangles("0 1 9\n", "t.txt", 4); }) ==
        "t.txt: line 1: vertex index 9 is out of range (the mesh has 4 vertices)");
  CHECK(error_message_of([] { (void)mien::decode_image("not an image", "p.png"); }) == "p.png: not a PNG or JPEG file");
  CHECK(error_message_of([] { (void)mien::Schema::parse("{}", "s.json"); }).rfind("s.json", 0) == 0);
  CHECK(error_message_of([] { (void)mien::parse_training_set("{\"format\": \"mien-model\"}", "set.json"); }).rfind("set.json: ", 0) ==
        0);
}
