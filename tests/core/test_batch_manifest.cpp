// mien batch's rows (batch_manifest.h): CSV and JSON manifests, emotion lists, the cross product.
#include <doctest/doctest.h>

#include <fstream>

#include "mien/batch_manifest.h"
#include "mien/emotion.h"
#include "mien/error.h"
#include "mien/image.h"
#include "test_common.h"

using namespace mien;
namespace fs = std::filesystem;

namespace {
fs::path write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST_CASE("batch manifest: CSV with an emotion column, quotes, comments and relative paths") {
  const auto dir = test::temp_dir("manifest-csv");
  const auto m = write(dir / "m.csv",
                       "# a comment\n"
                       "face,annotation,emotion,output\n"
                       "a.jpg,a.pts,\"happy=1,sad=0.5\",out/a_mix.png\r\n"
                       "/abs/b.png,,surprised=0.25,b.png\n");
  const auto rows = read_batch_manifest(m);
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].face == dir / "a.jpg");
  CHECK(rows[0].annotation == dir / "a.pts");
  CHECK(rows[0].emotion == parse_emotion("happy=1,sad=0.5"));
  CHECK(rows[0].output == dir / "out/a_mix.png");
  CHECK(rows[0].where == "m.csv line 3");
  CHECK(rows[1].face == fs::path("/abs/b.png"));
  CHECK_FALSE(rows[1].annotation.has_value());
  CHECK(rows[1].emotion == parse_emotion("surprised=0.25"));
}

TEST_CASE("batch manifest: CSV with one column per emotion") {
  const auto dir = test::temp_dir("manifest-cols");
  const auto m = write(dir / "m.csv", "output,face,happy,fear\nx.png,a.jpg,0.5,\ny.png,a.jpg,,1\n");
  const auto rows = read_batch_manifest(m);
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].emotion == parse_emotion("happy=0.5"));
  CHECK(rows[1].emotion == parse_emotion("fear=1"));
}

TEST_CASE("batch manifest: JSON rows in the three emotion spellings") {
  const auto dir = test::temp_dir("manifest-json");
  const auto m = write(dir / "m.json", R"({"rows": [
      {"face": "a.jpg", "emotion": "happy=1", "output": "1.png"},
      {"face": "a.jpg", "annotation": "a.json", "emotion": {"sad": 0.5}, "output": "2.png"},
      {"face": "a.jpg", "emotion": [0, 0, 1, 0, 0, 0], "output": "3.png"}]})");
  const auto rows = read_batch_manifest(m);
  REQUIRE(rows.size() == 3);
  CHECK(rows[0].emotion == parse_emotion("happy=1"));
  CHECK(rows[1].emotion == parse_emotion("sad=0.5"));
  CHECK(rows[1].annotation == dir / "a.json");
  CHECK(rows[2].emotion == parse_emotion("angry=1"));
  CHECK(rows[2].where == "m.json row 3");
}

TEST_CASE("batch manifest: malformed manifests name the file and the line") {
  const auto dir = test::temp_dir("manifest-bad");
  const auto fails = [&](const std::string& name, const std::string& text, const std::string& what) {
    CAPTURE(text);
    CHECK_THROWS_WITH_AS(read_batch_manifest(write(dir / name, text)), doctest::Contains(what.c_str()), FileError);
  };
  fails("a.csv", "face,colour,output\n", "unknown column 'colour'");
  fails("b.csv", "face,emotion\n", "face and output");
  fails("c.csv", "face,emotion,output\na.jpg,happy=1\n", "line 2: 2 fields");
  fails("d.csv", "face,emotion,output\na.jpg,joy=1,x.png\n", "line 2: emotion: unknown emotion 'joy'");
  fails("e.csv", "face,emotion,output\na.jpg,\"happy=1,x.png\n", "unterminated quote");
  fails("f.csv", "face,emotion,output\na.jpg,happy=1,x.png\nb.jpg,sad=1,x.png\n", "as f.csv line 2 does");
  fails("g.csv", "face,emotion,output\n", "no rows");
  fails("h.csv", "face,emotion,output\n,happy=1,x.png\n", "empty face");
  fails("i.json", "[{\"face\": \"a.jpg\"}]", "row 1: no output");
  fails("j.json", "[{\"face\": \"a.jpg\", \"output\": \"x.png\", \"emotion\": {\"joy\": 1}}]", "unknown emotion 'joy'");
  fails("k.json", "[{\"face\": \"a.jpg\", \"output\": \"x.png\", \"colour\": 1}]", "unknown key 'colour'");
  fails("l.json", "[{", "not valid JSON");
  CHECK_THROWS_AS(read_batch_manifest(write(dir / "m.txt", "x")), UsageError);
  CHECK_THROWS_AS(read_batch_manifest(dir / "missing.csv"), FileError);
}

TEST_CASE("batch: emotion lists, labels and the cross product of faces and emotions") {
  const auto list = parse_emotion_list("happy=1; sad=1;neutral;happy=0.5,fear=0.5");
  REQUIRE(list.size() == 4);
  CHECK(list[1] == parse_emotion("sad=1"));
  CHECK(list[2] == EmotionVector{});
  CHECK(emotion_label(list[0]) == "happy1");
  CHECK(emotion_label(list[2]) == "neutral");
  CHECK(emotion_label(list[3]) == "happy0.5_fear0.5");
  CHECK_THROWS_WITH_AS(parse_emotion_list("happy=1;;sad=1"), doctest::Contains("entry 2 is empty"), UsageError);
  CHECK_THROWS_WITH_AS(parse_emotion_list("happy=1;joy=1"), doctest::Contains("entry 2 'joy=1'"), UsageError);

  const auto dir = test::temp_dir("faces");
  write(dir / "b.jpg", "x");
  write(dir / "a.PNG", "x");
  write(dir / "a.fcp.json", "{}");
  write(dir / "notes.txt", "x");
  mien::save_png(dir / "a_happy1.png", Image(4, 4, 3, 200));  // a batch's own output, run into its folder
  const auto faces = list_face_photos(dir);
  REQUIRE(faces.size() == 2);
  CHECK(faces[0].filename() == "a.PNG");
  CHECK(annotation_beside(faces[0]) == dir / "a.fcp.json");
  CHECK_FALSE(annotation_beside(faces[1]).has_value());
  const auto rows = cross_product_rows(faces, {list[0], list[1], list[2]}, "out");
  REQUIRE(rows.size() == 6);
  CHECK(rows[0].output == fs::path("out/a_happy1.png"));
  CHECK(rows[4].output == fs::path("out/b_sad1.png"));
  CHECK(rows[4].where == "b.jpg x sad=1");
  CHECK(rows[0].annotation == dir / "a.fcp.json");
  CHECK_THROWS_AS(list_face_photos(dir / "none"), FileError);
  CHECK_THROWS_AS(list_face_photos(test::temp_dir("empty-faces")), FileError);
}
