// The one JSON reader (json_reader.h) and the loaders built on it: hostile nesting and
// sizes refused before any recursive walk, 64-bit integers checked before narrowing,
// every number of models and training sets checked for finiteness and range, and
// messages that name the file and the field and never carry the JSON library's text.
#include <fstream>

#include <nlohmann/json.hpp>

#include "mien/annotation.h"
#include "mien/error.h"
#include "mien/json_reader.h"
#include "mien/model.h"
#include "mien/paths.h"
#include "mien/training_set.h"
#include "test_common.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using mien::test::write_text;

/// The message of the FileError `f` throws ("" when it throws nothing).
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const mien::Error& e) {
    return e.what();
  }
  return {};
}

json bundled_model(const std::string& name) {
  return json::parse(mien::read_file(mien::test::assets() / "models" / name));
}

}  // namespace

TEST_CASE("json reader: nesting depth is counted without recursion, strings ignored") {
  CHECK(mien::json_nesting_depth("{}", 32) == 1);
  CHECK(mien::json_nesting_depth("[[1],[2,[3]]]", 32) == 3);
  CHECK(mien::json_nesting_depth(R"({"a":"[[[[\"]]]"})", 32) == 1);  // brackets and an escaped quote in a string
  CHECK(mien::json_nesting_depth(std::string(100000, '['), 32) == 33);  // stops at the limit
}

TEST_CASE("json reader: a 70,000-deep annotation is refused naming the file and the limit") {
  const auto dir = mien::test::temp_dir("json-deep");
  const fs::path f = dir / "deep.json";
  // The shape of the issue's crash: a point nested 70,000 deep (140 KB).
  write_text(f, R"({"format":"mien-annotation","version":1,"points":[)" + std::string(70000, '[') +
                    std::string(70000, ']') + "]}");
  const std::string e = error_of([&] { mien::read_annotation(f); });
  CHECK(e.find("deep.json: nested deeper than 32 levels") != std::string::npos);
  // The same through the point-file reader used by convert and warp.
  CHECK(error_of([&] { mien::read_point_file(f); }).find("nested deeper than 32") != std::string::npos);
}

TEST_CASE("json reader: 5 MB of unclosed brackets is refused at once, as a model and as a training set") {
  const auto dir = mien::test::temp_dir("json-brackets");
  const fs::path f = dir / "brackets.json";
  write_text(f, std::string(5 << 20, '['));
  // The depth message comes from the scan before parsing, which stops at depth 33; the
  // JSON parser (9.3 s and 420 MB on this file, recursively) would have said "not valid
  // JSON" instead. (No clock here: a time bound failed at load 10 on a fresh machine.)
  CHECK(error_of([&] { mien::load_model(f); }).find("brackets.json: nested deeper than 32") != std::string::npos);
  CHECK(error_of([&] { mien::read_training_set(f); }).find("brackets.json: nested deeper") != std::string::npos);
  CHECK(error_of([&] { mien::load_model(f); }).find("not valid JSON") == std::string::npos);
}

TEST_CASE("json reader: the size limit is checked and named") {
  const mien::JsonLimits tiny{100, 32};
  const std::string e = error_of([&] { mien::parse_json(std::string(200, ' ') + "{}", "big.json", tiny); });
  CHECK(e.find("big.json: is ") != std::string::npos);
  CHECK(e.find("limited to") != std::string::npos);
}

TEST_CASE("json reader: syntax errors name the file without the library's exception prefix") {
  const std::string e = error_of([] { mien::parse_json("{\"a\": [1, 2", "cut.json", mien::kSmallJsonLimits); });
  CHECK(e.find("cut.json: not valid JSON") != std::string::npos);
  CHECK(e.find("[json.exception") == std::string::npos);
}

TEST_CASE("json reader: \"version\": 4294967297 is not version 1 (annotation, model, training set)") {
  const auto dir = mien::test::temp_dir("json-version");
  const fs::path ann = dir / "a.json";
  write_text(ann, R"({"format":"mien-annotation","version":4294967297,"points":[]})");
  CHECK(error_of([&] { mien::read_annotation(ann); }).find("a.json: version: is 4294967297, outside 1..1") !=
        std::string::npos);

  json m = bundled_model("rbn1.json");
  m["version"] = 4294967297ULL;
  write_text(dir / "m.json", m.dump());
  CHECK(error_of([&] { mien::load_model(dir / "m.json"); }).find("version 4294967297 is not supported") !=
        std::string::npos);

  write_text(dir / "s.json", R"({"format":"mien-trainingset","version":4294967297,"samples":[]})");
  CHECK(error_of([&] { mien::read_training_set(dir / "s.json"); }).find("s.json: version: is 4294967297") !=
        std::string::npos);
  // Control: version 1 reads.
  write_text(dir / "s1.json", R"({"format":"mien-trainingset","version":1,"samples":[]})");
  CHECK_NOTHROW(mien::read_training_set(dir / "s1.json"));
}

TEST_CASE("json reader: bad points and \"placed\" are named, not printed") {
  const auto dir = mien::test::temp_dir("json-points");
  const std::string deep_value = std::string(20, '[') + std::string(20, ']');
  write_text(dir / "p.json", R"({"format":"mien-annotation","version":1,"points":[[1,2],)" + deep_value + "]}");
  const std::string e = error_of([&] { mien::read_annotation(dir / "p.json"); });
  CHECK(e.find("p.json: points[1]: expected a list of 2, got 1 entries") != std::string::npos);
  CHECK(e.find("[[[") == std::string::npos);  // the value itself is not in the message
  write_text(dir / "q.json", R"({"format":"mien-annotation","version":1,"points":[[1,2]],"placed":{"a":[[1]]}})");
  CHECK(error_of([&] { mien::read_annotation(dir / "q.json"); }).find("q.json: placed: expected an integer, got an object") !=
        std::string::npos);
  write_text(dir / "r.json", R"({"format":"mien-annotation","version":1,"points":[[1,2]],"placed":2})");
  CHECK(error_of([&] { mien::read_annotation(dir / "r.json"); }).find("placed: is 2 but \"points\" holds 1 points") !=
        std::string::npos);
  write_text(dir / "far.json", R"({"format":"mien-annotation","version":1,"points":[[1e300,2]]})");
  CHECK(error_of([&] { mien::read_annotation(dir / "far.json"); }).find("far.json: points[0][0]: is 1e+300, outside") !=
        std::string::npos);
}

TEST_CASE("json reader: model weights and centres of 1e10, -9.2e18 and 1e308 are refused naming the field") {
  const auto dir = mien::test::temp_dir("json-model-fields");
  const fs::path f = dir / "bad.json";
  for (const double v : {1e10, -9.2e18, 1e308}) {
    INFO("value ", v);
    json m = bundled_model("rbn1.json");
    m["weights"][0][3] = v;
    write_text(f, m.dump());
    CHECK(error_of([&] { mien::load_model(f); }).find("bad.json: weights[0][3]: is ") != std::string::npos);
    m = bundled_model("rbn1.json");
    m["centres"][2][1] = v;
    write_text(f, m.dump());
    CHECK(error_of([&] { mien::load_model(f); }).find("bad.json: centres[2][1]: is ") != std::string::npos);
    m = bundled_model("additive.json");
    m["curves"][0]["knots"][0]["displacement"][5] = v;
    write_text(f, m.dump());
    CHECK(error_of([&] { mien::load_model(f); }).find("bad.json: curves[0].knots[0].displacement[5]: is ") !=
          std::string::npos);
  }
  // The bundled models themselves load (the bounds leave room for rbn1's 6e7 weights).
  for (const char* name : {"rbn1.json", "rbn2.json", "additive.json"}) {
    INFO(name);
    CHECK_NOTHROW(mien::load_model(mien::test::assets() / "models" / name));
  }
}

TEST_CASE("json reader: an additive model with output_size -1 names the file and the field") {
  const auto dir = mien::test::temp_dir("json-output-size");
  json m = bundled_model("additive.json");
  m["output_size"] = -1;
  write_text(dir / "neg.json", m.dump());
  const std::string e = error_of([&] { mien::load_model(dir / "neg.json"); });
  CHECK(e.find("neg.json: output_size: is -1, outside") != std::string::npos);
  CHECK(e.find("max_size") == std::string::npos);
}

TEST_CASE("json reader: a model whose fields are in range but whose outputs are not a face is refused") {
  const auto dir = mien::test::temp_dir("json-model-output");
  json m = bundled_model("rbn2.json");
  // Every weight 1e8 (inside the per-field bound): the face would move by ~1e8 base.
  int sign = 1;
  for (auto& row : m["weights"]) {
    for (auto& w : row) w = sign * 1e8;
    sign = -sign;  // alternating, so the normalized basis cannot cancel them out
  }
  write_text(dir / "wild.json", m.dump());
  CHECK(error_of([&] { mien::load_model(dir / "wild.json"); }).find("wild.json: the model moves point ") !=
        std::string::npos);
}

TEST_CASE("json reader: training-set emotions outside the sliders' range are refused") {
  const auto dir = mien::test::temp_dir("json-set-emotion");
  json set = json::parse(mien::read_file(mien::test::assets() / "training" / "default.json"));
  set["samples"][3]["emotion"][0] = 1e308;
  write_text(dir / "set.json", set.dump());
  CHECK(error_of([&] { mien::read_training_set(dir / "set.json"); }).find("set.json: samples[3].emotion[0]: is 1e+308, outside [0, 1]") !=
        std::string::npos);
  set["samples"][3]["emotion"][0] = 2.5;
  write_text(dir / "set.json", set.dump());
  CHECK(error_of([&] { mien::read_training_set(dir / "set.json"); }).find("samples[3].emotion[0]: is 2.5") !=
        std::string::npos);
}

TEST_CASE("json reader: a .pts with text after its closing brace is refused") {
  const auto dir = mien::test::temp_dir("json-pts-trailer");
  write_text(dir / "a.pts", "version: 1\nn_points: 1\n{\n1 2\n}\n3 4\n");
  CHECK(error_of([&] { mien::read_point_file(dir / "a.pts"); }).find("a.pts: line 6: text after the '}'") !=
        std::string::npos);
  write_text(dir / "b.pts", "version: 1\nn_points: 1\n{\n1 2\n}\n\n  \n");  // blank lines are fine
  CHECK(mien::read_point_file(dir / "b.pts").points.size() == 1);
}
