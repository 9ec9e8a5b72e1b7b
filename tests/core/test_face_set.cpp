// Face sets in the London layout: fcp30.csv rows, neutral/smile pairs, image paths.
#include <fstream>

#include "mien/error.h"
#include "mien/face_set.h"
#include "test_common.h"

namespace fs = std::filesystem;

namespace {

std::string header() {
  std::string h = "subject,expression,source";
  for (int i = 0; i < 30; ++i) h += ",x" + std::to_string(i) + ",y" + std::to_string(i);
  return h + "\n";
}

std::string row(const std::string& subject, const std::string& expression, const std::string& source, double base) {
  std::string r = subject + "," + expression + "," + source;
  for (int i = 0; i < 30; ++i) r += "," + std::to_string(base + i) + "," + std::to_string(base + 100 + i);
  return r + "\n";
}

fs::path write_csv(const std::string& name, const std::string& text) {
  const auto dir = mien::test::temp_dir("faceset-" + name);
  std::ofstream(dir / "fcp30.csv", std::ios::binary) << text;
  return dir;
}

}  // namespace

TEST_CASE("face set: rows, lookups and neutral/smile pairs") {
  const auto dir = write_csv("rows", header() + row("001", "neutral", "dlib", 1) + row("001", "smile", "dlib", 2) +
                                         row("001", "neutral", "human", 3) + row("002", "neutral", "dlib", 4) +
                                         row("003", "smile", "dlib", 5) + row("003", "neutral", "dlib", 6));
  const auto set = mien::FaceSet::load(dir);
  REQUIRE(set.records().size() == 6);
  CHECK(set.subjects() == std::vector<std::string>{"001", "002", "003"});
  const auto* r = set.find("001", "smile", "dlib");
  REQUIRE(r);
  CHECK(r->points.size() == 30);
  CHECK(r->points[0] == mien::Vec2(2, 102));
  CHECK(r->points[29] == mien::Vec2(31, 131));
  CHECK(set.find("002", "smile", "dlib") == nullptr);
  CHECK(set.by_source("human").size() == 1);

  const auto pairs = set.pairs("dlib");
  REQUIRE(pairs.size() == 2);  // 002 has no smile
  CHECK(pairs[0].neutral->subject == "001");
  CHECK(pairs[0].expressive->expression == "smile");
  CHECK(pairs[1].neutral->points[0].x == 6);
  CHECK(pairs[1].expressive->points[0].x == 5);
  CHECK(set.pairs("human").empty());

  CHECK(set.image_path(*r) == dir / "images" / "001_smile.jpg");
}

TEST_CASE("face set: bad rows are FileErrors with the line number") {
  auto check = [](const std::string& name, const std::string& text, const std::string& expected) {
    const auto dir = write_csv(name, text);
    CHECK_THROWS_WITH_AS(mien::FaceSet::load(dir), doctest::Contains(((dir / "fcp30.csv").string() + ": " + expected).c_str()),
                         mien::FileError);
  };
  check("header", "subject,expression\n", "line 1: expected the header");
  std::string short_row = row("001", "neutral", "dlib", 1);
  short_row = short_row.substr(0, short_row.rfind(',')) + "\n";
  check("columns", header() + row("001", "neutral", "dlib", 1) + short_row, "line 3: expected 63 columns, got 62");
  std::string bad = row("001", "neutral", "dlib", 1);
  bad.replace(bad.find(",1.000000,"), 10, ",abc,");
  check("number", header() + bad, "line 2: x0: expected a number, got 'abc'");
  std::string nan = row("001", "neutral", "dlib", 1);
  nan.replace(nan.find(",101.000000,"), 12, ",nan,");
  check("nan", header() + nan, "line 2: y0: non-finite coordinate 'nan'");
  check("duplicate", header() + row("001", "neutral", "dlib", 1) + row("001", "neutral", "dlib", 2),
        "line 3: duplicate row for 001,neutral,dlib");
  CHECK_THROWS_WITH_AS(mien::FaceSet::load(mien::test::temp_dir("faceset-none")), doctest::Contains("cannot open"),
                       mien::FileError);
}

TEST_CASE("face set: the shared London and lisa sets load") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const auto london = mien::FaceSet::load(*data / "london");
  CHECK(london.records().size() == 207);  // 69 subjects x (dlib neutral, dlib smile, human neutral)
  CHECK(london.subjects().size() == 69);
  const auto pairs = london.pairs("dlib");
  CHECK(pairs.size() == 69);
  for (const auto& p : pairs) CHECK(fs::is_regular_file(london.image_path(*p.expressive)));
  const auto lisa = mien::FaceSet::load(*data / "lisa");
  CHECK(lisa.by_source("dlib").size() == 4);
  CHECK(lisa.by_source("faceplusplus").size() == 4);
  // One image per subject there: the path falls back to images/<subject>.jpg.
  CHECK(lisa.image_path("lisa2", "neutral") == *data / "lisa" / "images" / "lisa2.jpg");
}
