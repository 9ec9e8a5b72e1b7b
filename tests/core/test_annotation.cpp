// Annotation files: mien JSON, iBUG .pts, WebMorph .tem; the 68/189 -> FCP30 mapping
// tables; and the errors for bad files.
#include <fstream>
#include <limits>
#include <random>

#include "mien/annotation.h"
#include "mien/error.h"
#include "mien/face_set.h"
#include "mien/paths.h"
#include "test_common.h"

using mien::Shape;
using mien::Vec2;
namespace fs = std::filesystem;

namespace {

using mien::test::write_text;

/// Points with "ugly" doubles (full 53-bit mantissas), so round trips test every digit.
Shape random_points(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(0.25, 4000.0);
  Shape s;
  for (std::size_t i = 0; i < n; ++i) s.emplace_back(coord(rng), coord(rng));
  return s;
}

std::string pts_text(const std::vector<std::string>& lines, int n_points) {
  std::string t = "version: 1\nn_points: " + std::to_string(n_points) + "\n{\n";
  for (const auto& l : lines) t += l + "\n";
  return t + "}\n";
}

}  // namespace

TEST_CASE("annotation: JSON, .pts and .tem round trips are exact (shortest round-trip digits)") {
  const auto dir = mien::test::temp_dir("annotation-roundtrip");
  for (std::size_t n : {30u, 68u, 189u, 7u}) {
    const Shape points = random_points(n, static_cast<unsigned>(n));
    for (const char* ext : {".json", ".pts", ".tem"}) {
      INFO(n, " points, ", ext);
      const fs::path p = dir / (std::string("points") + ext);
      mien::write_point_file(p, points);
      const mien::PointSet back = mien::read_point_file(p);
      CHECK(back.points == points);  // bit-exact
      CHECK(back.layout == (n == 30    ? mien::PointLayout::fcp30
                            : n == 68  ? mien::PointLayout::ibug68
                            : n == 189 ? mien::PointLayout::frl189
                                       : mien::PointLayout::other));
    }
  }
}

TEST_CASE("annotation: mien JSON keeps the image and partial annotations") {
  const auto dir = mien::test::temp_dir("annotation-json");
  mien::Annotation a{random_points(12, 3), "faces/anna.png"};
  CHECK(!a.complete());
  mien::write_annotation(dir / "anna.json", a);
  const std::string text = mien::read_file(dir / "anna.json");
  CHECK(text.find("\"format\": \"mien-annotation\"") != std::string::npos);
  CHECK(text.find("\"schema\": \"fcp30\"") != std::string::npos);
  CHECK(text.find("\"placed\": 12") != std::string::npos);
  const mien::Annotation back = mien::read_annotation(dir / "anna.json");
  CHECK(back.points == a.points);
  CHECK(back.image == fs::path("faces/anna.png"));
  CHECK(back.placed() == 12);

  a.points = random_points(30, 4);
  mien::write_annotation(dir / "full.json", a);
  CHECK(mien::read_annotation(dir / "full.json").complete());
  // A 30-point JSON is also a point file and gives FCP30 directly.
  CHECK(mien::read_fcp30(dir / "full.json") == a.points);
  // An annotation written as .pts goes through the pts reader (image is not kept there).
  mien::write_annotation(dir / "full.pts", a);
  CHECK(mien::read_annotation(dir / "full.pts").points == a.points);
}

TEST_CASE("annotation: .pts centres pixels at integers, we convert by 0.5 once") {
  const auto dir = mien::test::temp_dir("annotation-pts");
  std::vector<std::string> lines(30, "10 20");
  lines[1] = "0 0";
  lines[2] = "\t  3.25\t-1  ";  // any whitespace
  write_text(dir / "a.pts", pts_text(lines, 30));
  const Shape s = mien::read_fcp30(dir / "a.pts");
  CHECK(s[0] == Vec2(10.5, 20.5));
  CHECK(s[1] == Vec2(0.5, 0.5));
  CHECK(s[2] == Vec2(3.75, -0.5));

  mien::write_point_file(dir / "b.pts", Shape{{10.5, 20.5}, {1.0, 2.0}});
  CHECK(mien::read_file(dir / "b.pts") == "version: 1\nn_points: 2\n{\n10 20\n0.5 1.5\n}\n");
}

TEST_CASE("annotation: iBUG-68 maps to FCP30 through the schema (means of two points)") {
  Shape ibug;
  for (int i = 0; i < 68; ++i) ibug.emplace_back(i, 1000 + 2 * i);
  const Shape f = mien::map_to_fcp30(ibug, mien::PointLayout::ibug68);
  REQUIRE(f.size() == 30);
  CHECK(f[0] == Vec2(17, 1034));             // brow.L.outer = 17
  CHECK(f[11] == Vec2(37.5, 1075));          // eye.L.top = mean(37, 38)
  CHECK(f[12] == Vec2(39, 1078));            // eye.L.inner = 39
  CHECK(f[17] == Vec2(46.5, 1093));          // eye.R.bottom = mean(46, 47)
  CHECK(f[29] == Vec2(66, 1132));            // lip.inner.lower = 66

  const auto dir = mien::test::temp_dir("annotation-ibug");
  mien::write_point_file(dir / "dlib.pts", ibug);
  CHECK(mien::read_fcp30(dir / "dlib.pts") == f);
  CHECK_THROWS_AS(mien::map_to_fcp30(Shape(67), mien::PointLayout::ibug68), mien::DataError);
  CHECK_THROWS_AS(mien::map_to_fcp30(Shape(68), mien::PointLayout::other), mien::DataError);
}

TEST_CASE("annotation: every London .tem parses and survives a round trip") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const auto dir = mien::test::temp_dir("annotation-tem");
  int files = 0;
  for (const auto& entry : fs::directory_iterator(*data / "london" / "tem")) {
    if (entry.path().extension() != ".tem") continue;
    INFO(entry.path().string());
    const mien::PointSet set = mien::read_point_file(entry.path());
    CHECK(set.points.size() == 189);
    CHECK(set.layout == mien::PointLayout::frl189);
    // The trailer is the line definitions: a count, then per line "closed", "n", indices.
    CHECK(set.tem_lines.rfind("44\n", 0) == 0);
    mien::write_point_file(dir / "copy.tem", set.points, set.tem_lines);
    const mien::PointSet back = mien::read_point_file(dir / "copy.tem");
    CHECK(back.points == set.points);
    CHECK(back.tem_lines == set.tem_lines);
    ++files;
  }
  CHECK(files == 69);

  // lisa's templates use WebMorph's 106-point Face++ layout: readable, but not FCP30.
  const mien::PointSet lisa = mien::read_point_file(*data / "lisa" / "tem" / "lisa1.tem");
  CHECK(lisa.points.size() == 106);
  CHECK(lisa.layout == mien::PointLayout::other);
  CHECK_THROWS_WITH_AS(mien::read_fcp30(*data / "lisa" / "tem" / "lisa1.tem"),
                       doctest::Contains("lisa1.tem: has 106 points; expected 30 (FCP30), 68 (iBUG) or 189 (FRL)"),
                       mien::FileError);
}

TEST_CASE("annotation: FRL-189 table maps London's .tem onto the human rows of fcp30.csv") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const auto set = mien::FaceSet::load(*data / "london");
  const auto humans = set.by_source("human");
  REQUIRE(humans.size() == 69);
  double worst = 0;
  for (const auto* r : humans) {
    const Shape mapped = mien::read_fcp30(*data / "london" / "tem" / (r->subject + "_neutral.tem"));
    for (std::size_t i = 0; i < 30; ++i) {
      worst = std::max(worst, std::abs(mapped[i].x - r->points[i].x));
      worst = std::max(worst, std::abs(mapped[i].y - r->points[i].y));
    }
  }
  // The CSV has two decimals: rounding alone explains up to 0.005 px.
  CHECK(worst <= 0.005 + 1e-9);
  MESSAGE("largest |tem mapped - csv human| = ", worst, " px");
}

TEST_CASE("annotation: bad files are FileErrors naming the file and the problem") {
  const auto dir = mien::test::temp_dir("annotation-errors");
  std::vector<std::string> good(30, "1 2");

  CHECK_THROWS_WITH_AS(mien::read_fcp30(dir / "missing.pts"), doctest::Contains("missing.pts: cannot open"),
                       mien::FileError);
  CHECK_THROWS_WITH_AS(mien::read_point_file(dir / "a.txt"), doctest::Contains("unknown point file extension"),
                       mien::FileError);

  // Wrong point count for FCP30.
  write_text(dir / "31.pts", pts_text(std::vector<std::string>(31, "1 2"), 31));
  CHECK_THROWS_WITH_AS(mien::read_fcp30(dir / "31.pts"), doctest::Contains("31.pts: has 31 points; expected 30"),
                       mien::FileError);
  // Header count mismatch.
  write_text(dir / "short.pts", pts_text(std::vector<std::string>(67, "1 2"), 68));
  CHECK_THROWS_WITH_AS(mien::read_point_file(dir / "short.pts"),
                       doctest::Contains("short.pts: header says n_points: 68 but the file lists 67 points"),
                       mien::FileError);
  // Bad number, with its line.
  auto bad = good;
  bad[0] = "abc 2";
  write_text(dir / "abc.pts", pts_text(bad, 30));
  CHECK_THROWS_WITH_AS(mien::read_point_file(dir / "abc.pts"),
                       doctest::Contains("abc.pts: line 4: expected 2 numbers, got 'abc 2'"), mien::FileError);
  bad[0] = "1 2 3";
  write_text(dir / "three.pts", pts_text(bad, 30));
  CHECK_THROWS_WITH_AS(mien::read_point_file(dir / "three.pts"), doctest::Contains("line 4: expected 2 numbers"),
                       mien::FileError);
  // NaN and infinity.
  bad[0] = "nan 2";
  write_text(dir / "nan.pts", pts_text(bad, 30));
  CHECK_THROWS_WITH_AS(mien::read_point_file(dir / "nan.pts"), doctest::Contains("line 4: non-finite coordinate 'nan'"),
                       mien::FileError);
  // No closing brace (cut file).
  write_text(dir / "cut.pts", "version: 1\nn_points: 30\n{\n1 2\n");
  CHECK_THROWS_WITH_AS(mien::read_point_file(dir / "cut.pts"), doctest::Contains("no '}'"), mien::FileError);

  // .tem: count larger than the points present; bad count line.
  write_text(dir / "short.tem", "189\n1\t2\n3\t4\n");
  CHECK_THROWS_WITH_AS(mien::read_point_file(dir / "short.tem"),
                       doctest::Contains("short.tem: header says 189 points but the file ends after 2"),
                       mien::FileError);
  write_text(dir / "count.tem", "many\n1\t2\n");
  CHECK_THROWS_WITH_AS(mien::read_point_file(dir / "count.tem"), doctest::Contains("line 1: expected the point count"),
                       mien::FileError);
  write_text(dir / "notrailer.tem", "2\n1\t2\n3\t4\n");
  CHECK_THROWS_WITH_AS(mien::read_point_file(dir / "notrailer.tem"),
                       doctest::Contains("notrailer.tem: line definitions end early: expected the number of line "
                                         "definitions at line 4"),
                       mien::FileError);
  write_text(dir / "cutline.tem", "2\n1\t2\n3\t4\n1\n0\n3\n0 1\n");
  CHECK_THROWS_WITH_AS(mien::read_point_file(dir / "cutline.tem"),
                       doctest::Contains("cutline.tem: line 7: expected 3 point indices, got 2"), mien::FileError);
  write_text(dir / "index.tem", "2\n1\t2\n3\t4\n1\n0\n2\n0 2\n");
  CHECK_THROWS_WITH_AS(mien::read_point_file(dir / "index.tem"),
                       doctest::Contains("line 7: point index 2 is not below the point count 2"), mien::FileError);
  write_text(dir / "ok.tem", "2\n1\t2\n3\t4\n1\n0\n2\n0 1\nextra text kept as it is\n");
  CHECK(mien::read_point_file(dir / "ok.tem").tem_lines == "1\n0\n2\n0 1\nextra text kept as it is\n");
  write_text(dir / "nan.tem", "2\n1\t2\n3\tNaN\n0\n");
  CHECK_THROWS_WITH_AS(mien::read_point_file(dir / "nan.tem"), doctest::Contains("line 3: non-finite"), mien::FileError);

  // JSON: truncated, NaN (written as null by JSON writers), too many points, placed mismatch.
  mien::write_annotation(dir / "ok.json", mien::Annotation{random_points(30, 1), {}});
  const std::string json = mien::read_file(dir / "ok.json");
  write_text(dir / "truncated.json", json.substr(0, json.size() / 2));
  CHECK_THROWS_WITH_AS(mien::read_annotation(dir / "truncated.json"), doctest::Contains("truncated.json: not valid JSON"),
                       mien::FileError);
  write_text(dir / "null.json", R"({"format":"mien-annotation","version":1,"schema":"fcp30","points":[[1,2],[null,3]]})");
  CHECK_THROWS_WITH_AS(mien::read_annotation(dir / "null.json"),
                       doctest::Contains("null.json: points[1][0]: expected a number, got null"),
                       mien::FileError);
  write_text(dir / "placed.json", R"({"format":"mien-annotation","version":1,"placed":3,"points":[[1,2]]})");
  CHECK_THROWS_WITH_AS(mien::read_annotation(dir / "placed.json"), doctest::Contains("placed: is 3 but"),
                       mien::FileError);
  write_text(dir / "format.json", R"({"format":"something","version":1,"points":[]})");
  CHECK_THROWS_WITH_AS(mien::read_annotation(dir / "format.json"), doctest::Contains("format.json: format: is"), mien::FileError);
  mien::write_point_file(dir / "68.json", random_points(68, 2));
  CHECK_THROWS_WITH_AS(mien::read_annotation(dir / "68.json"), doctest::Contains("schema \"ibug68\""), mien::FileError);
  CHECK(mien::read_fcp30(dir / "68.json").size() == 30);  // ...but maps as a point file

  // Writing non-finite points fails and leaves the previous file as it was.
  Shape nan_points = random_points(30, 5);
  nan_points[4].x = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH_AS(mien::write_point_file(dir / "ok.json", nan_points), doctest::Contains("point 4"),
                       mien::FileError);
  CHECK(mien::read_file(dir / "ok.json") == json);
}

TEST_CASE("annotation: every prefix of a valid file either reads or is a FileError, never a crash") {
  const auto dir = mien::test::temp_dir("annotation-prefixes");
  const Shape points = random_points(30, 11);
  for (const char* ext : {".json", ".pts", ".tem"}) {
    const fs::path whole = dir / (std::string("whole") + ext);
    mien::write_point_file(whole, points);
    const std::string text = mien::read_file(whole);
    int refused = 0, read = 0;
    for (std::size_t n = 0; n < text.size(); ++n) {
      write_text(dir / (std::string("cut") + ext), text.substr(0, n));
      try {
        const Shape got = mien::read_fcp30(dir / (std::string("cut") + ext));
        // A cut that still reads must have lost nothing but trailing text.
        CHECK(got == points);
        ++read;
      } catch (const mien::FileError&) {
        ++refused;
      }
    }
    INFO(ext, ": ", refused, " refused, ", read, " read");
    // Only the cut of the final newline may still read: .json and .pts need their
    // closing bracket, .tem its line definitions ("0" lines here).
    CHECK(read == 1);
    CHECK(refused == static_cast<int>(text.size()) - 1);
  }
}
