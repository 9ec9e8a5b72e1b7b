// The FCP30 schema file against docs/fcp30.md, and the loader's errors.
#include <algorithm>
#include <fstream>

#include "mien/error.h"
#include "mien/paths.h"
#include "mien/schema.h"
#include "test_common.h"

using mien::Schema;

namespace {

using mien::test::write_text;

std::string bundled_schema_text() { return mien::read_file(mien::test::assets() / "fcp30.json"); }

}  // namespace

TEST_CASE("schema: bundled FCP30 has the order, names and groups of fcp30.md") {
  const Schema& s = Schema::fcp30();
  REQUIRE(s.size() == 30);
  CHECK(s.name() == "fcp30");
  // Spot checks across the table (first, frame points, last of each group).
  CHECK(s.point(0).name == "brow.L.outer");
  CHECK(s.point(9).name == "brow.R.outer");
  CHECK(s.point(12).name == "eye.L.inner");
  CHECK(s.point(14).name == "eye.R.inner");
  CHECK(s.point(17).name == "eye.R.bottom");
  CHECK(s.point(18).name == "mouth.L.corner");
  CHECK(s.point(29).name == "lip.inner.lower");
  CHECK(s.point(20).where == "centre of the top of the upper lip");
  CHECK(s.index_of("lip.inner.R") == 28);
  CHECK(s.index_of("nose.tip") == -1);

  CHECK(s.frame_left() == 12);
  CHECK(s.frame_right() == 14);

  CHECK(s.group_names() == std::vector<std::string>{"brows", "eyes", "mouth"});
  std::vector<int> brows, eyes, mouth;
  for (int i = 0; i < 10; ++i) brows.push_back(i);
  for (int i = 10; i < 18; ++i) eyes.push_back(i);
  for (int i = 18; i < 30; ++i) mouth.push_back(i);
  CHECK(s.group("brows") == brows);
  CHECK(s.group("eyes") == eyes);
  CHECK(s.group("mouth") == mouth);
  CHECK(s.group("nose").empty());
}

TEST_CASE("schema: mapping tables match fcp30.md, mean(a,b) as two indices") {
  const Schema& s = Schema::fcp30();
  // The full iBUG-68 column, row by row from the table.
  const std::vector<std::vector<int>> ibug = {
      {17}, {18}, {19}, {20}, {21}, {22}, {23}, {24}, {25}, {26}, {36}, {37, 38}, {39}, {40, 41}, {42},
      {43, 44}, {45}, {46, 47}, {48}, {50}, {51}, {52}, {54}, {56}, {57}, {58}, {60}, {62}, {64}, {66}};
  const std::vector<std::vector<int>> frl = {
      {71}, {72}, {73, 74}, {74, 75}, {75}, {78}, {78, 79}, {79, 80}, {81}, {82}, {18}, {20}, {22}, {29}, {23},
      {25}, {27}, {32}, {87}, {89}, {90}, {91}, {93}, {107}, {106}, {105}, {94, 99}, {96}, {98, 103}, {101}};
  for (std::size_t i = 0; i < 30; ++i) {
    INFO("point ", i);
    CHECK(s.point(i).ibug68 == ibug[i]);
    CHECK(s.point(i).frl189 == frl[i]);
  }
}

TEST_CASE("schema: mirror pairs pair image-left with image-right points") {
  const auto pairs = Schema::fcp30().mirror_pairs();
  using P = std::pair<int, int>;
  const std::vector<P> expected = {{0, 9}, {1, 8}, {2, 7}, {3, 6}, {4, 5}, {10, 16}, {11, 15},
                                   {12, 14}, {13, 17}, {18, 22}, {19, 21}, {25, 23}, {26, 28}};
  // lip.lower.L is 25 and lip.lower.R is 23: the pair is reported from the L side.
  CHECK(pairs.size() == expected.size());
  for (const P& e : expected) {
    const bool found = std::find(pairs.begin(), pairs.end(), e) != pairs.end() ||
                       std::find(pairs.begin(), pairs.end(), P{e.second, e.first}) != pairs.end();
    CHECK_MESSAGE(found, "pair ", e.first, "-", e.second);
  }
}

TEST_CASE("schema: load errors name the file and the entry") {
  const auto dir = mien::test::temp_dir("schema");
  const std::string good = bundled_schema_text();

  CHECK_THROWS_WITH_AS(Schema::load(dir / "absent.json"), doctest::Contains("absent.json: cannot open"),
                       mien::FileError);

  write_text(dir / "truncated.json", good.substr(0, good.size() / 2));
  CHECK_THROWS_WITH_AS(Schema::load(dir / "truncated.json"), doctest::Contains("not valid JSON"), mien::FileError);

  auto edited = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const auto at = t.find(from);
    REQUIRE(at != std::string::npos);
    t.replace(at, from.size(), to);
    write_text(dir / "edited.json", t);
    return dir / "edited.json";
  };
  CHECK_THROWS_WITH_AS(Schema::load(edited("\"ibug68\": [45]", "\"ibug68\": [68]")),
                       doctest::Contains("points[16].ibug68[0]: is 68, outside 0..67"), mien::FileError);
  CHECK_THROWS_WITH_AS(Schema::load(edited("\"group\": \"eyes\"", "\"group\": \"ears\"")),
                       doctest::Contains("points[10]: group \"ears\""), mien::FileError);
  CHECK_THROWS_WITH_AS(Schema::load(edited("\"name\": \"brow.L.outer_mid\"", "\"name\": \"brow.L.outer\"")),
                       doctest::Contains("points[1]: duplicate name"), mien::FileError);
  CHECK_THROWS_WITH_AS(Schema::load(edited("\"right\": 14", "\"right\": 12")), doctest::Contains("frame"),
                       mien::FileError);
  CHECK_THROWS_WITH_AS(Schema::load(edited("\"version\": 1", "\"version\": 7")),
                       doctest::Contains("unsupported version 7"), mien::FileError);
  CHECK_THROWS_WITH_AS(Schema::load(edited("\"sad\"", "\"glad\"")), doctest::Contains("emotions[1]"),
                       mien::FileError);
  // The unedited text loads (the edits above are what fails, not the copy).
  write_text(dir / "copy.json", good);
  CHECK(Schema::load(dir / "copy.json").size() == 30);
}
