// Training set files: write/read round trip, paths relative to the set file, inline
// annotations, the samples handed to training, and errors that name file and entry.
#include <fstream>
#include <random>

#include "mien/error.h"
#include "mien/face_frame.h"
#include "mien/paths.h"
#include "mien/training_set.h"
#include "test_common.h"

using mien::Shape;
using mien::Vec2;
namespace fs = std::filesystem;

namespace {

using mien::test::write_text;

Shape face(unsigned seed, double smile = 0.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-3.0, 3.0);
  Shape s;
  for (int i = 0; i < 30; ++i) s.emplace_back(100.0 + 12.0 * (i % 10) + jitter(rng), 80.0 + 30.0 * (i / 10) + jitter(rng));
  s[12] = {140, 110};
  s[14] = {180, 111};
  s[18].x -= 6 * smile;  // mouth corners out and up
  s[18].y -= 4 * smile;
  s[22].x += 6 * smile;
  s[22].y -= 4 * smile;
  return s;
}

mien::TrainingSet example_set() {
  mien::TrainingSet set;
  set.description = "two subjects";
  set.provenance = "made up by test_training_set.cpp";
  mien::Subject anna;
  anna.id = "anna";
  anna.neutral_path = "anna/neutral.json";
  anna.neutral = {face(1), "anna.png"};
  anna.expressive.push_back({"anna/happy.json", {face(1, 1.0), "anna_happy.png"}, {1, 0, 0, 0, 0, 0}, true});
  anna.expressive.push_back({"anna/unsure.json", {face(1, 0.3), {}}, {}, false});  // not labelled yet
  mien::Subject ben;
  ben.id = "ben";
  ben.neutral = {face(2), {}};  // inline
  ben.expressive.push_back({{}, {face(2, 0.5), {}}, {0.5, 0.25, 0, 0, 0, 0}, true});
  set.subjects = {anna, ben};
  mien::DerivedSample d;
  d.emotion = {0, 0, 0, 0, 1, 0};
  d.displacement.assign(60, 0.0);
  d.displacement[41] = 0.125;
  d.origin = "authored";
  d.note = "surprise prototype";
  set.samples.push_back(d);
  return set;
}

}  // namespace

TEST_CASE("training set: write then read gives the same set, annotations land beside it") {
  const auto dir = mien::test::temp_dir("trainingset-roundtrip");
  const mien::TrainingSet set = example_set();
  mien::write_training_set(dir / "set.json", set);
  CHECK(fs::is_regular_file(dir / "anna" / "neutral.json"));
  CHECK(fs::is_regular_file(dir / "anna" / "happy.json"));
  CHECK(fs::is_regular_file(dir / "anna" / "unsure.json"));

  const mien::TrainingSet back = mien::read_training_set(dir / "set.json");
  CHECK(back.file == dir / "set.json");
  CHECK(back.description == set.description);
  CHECK(back.provenance == set.provenance);
  REQUIRE(back.subjects.size() == 2);
  CHECK(back.subjects[0].id == "anna");
  CHECK(back.subjects[0].neutral_path == fs::path("anna/neutral.json"));
  CHECK(back.subjects[0].neutral.points == set.subjects[0].neutral.points);
  CHECK(back.subjects[0].neutral.image == fs::path("anna.png"));
  REQUIRE(back.subjects[0].expressive.size() == 2);
  CHECK(back.subjects[0].expressive[0].labelled);
  CHECK(back.subjects[0].expressive[0].emotion == mien::EmotionVector{1, 0, 0, 0, 0, 0});
  CHECK(back.subjects[0].expressive[0].annotation.points == set.subjects[0].expressive[0].annotation.points);
  CHECK(!back.subjects[0].expressive[1].labelled);
  CHECK(back.subjects[1].neutral_path.empty());
  CHECK(back.subjects[1].neutral.points == set.subjects[1].neutral.points);
  CHECK(back.subjects[1].expressive[0].annotation_path.empty());
  CHECK(back.subjects[1].expressive[0].emotion == mien::EmotionVector{0.5, 0.25, 0, 0, 0, 0});
  REQUIRE(back.samples.size() == 1);
  CHECK(back.samples[0].displacement == set.samples[0].displacement);
  CHECK(back.samples[0].origin == "authored");
  CHECK(back.samples[0].note == "surprise prototype");
  CHECK(back.samples[0].emotion == mien::EmotionVector{0, 0, 0, 0, 1, 0});

  // The written file names the emotion order and schema.
  const std::string text = mien::read_file(dir / "set.json");
  CHECK(text.find("\"happy\",\n    \"sad\"") != std::string::npos);
  CHECK(text.find("\"format\": \"mien-trainingset\"") != std::string::npos);
}

TEST_CASE("training set: training samples are the labelled pairs' displacements plus derived samples") {
  const auto dir = mien::test::temp_dir("trainingset-samples");
  mien::write_training_set(dir / "set.json", example_set());
  const auto samples = mien::read_training_set(dir / "set.json").training_samples();
  REQUIRE(samples.size() == 3);  // anna happy, ben mix, one derived (anna's unlabelled one skipped)
  CHECK(samples[0].source == "anna/happy.json");
  CHECK(samples[0].displacement == mien::normalized_displacement(face(1), face(1, 1.0)));
  CHECK(samples[0].emotion == mien::EmotionVector{1, 0, 0, 0, 0, 0});
  CHECK(samples[1].source == "subjects[1].expressive[0] (inline)");
  CHECK(samples[1].displacement == mien::normalized_displacement(face(2), face(2, 0.5)));
  CHECK(samples[2].source == "samples[0] (authored)");
  CHECK(samples[2].displacement[41] == 0.125);
  // By hand: the left mouth corner moves (-6, -4) px; the eye line is (40, 1) px (the
  // frame points do not move), so base^2 = 1601, the normalized x shift is
  // (-6, -4).(40, 1) / 1601 and the y shift along the face's up axis, (1, -40) in pixels,
  // is (-6, -4).(1, -40) / 1601 = +154/1601: the corner goes up.
  CHECK(samples[0].displacement[2 * 18] == doctest::Approx(-244.0 / 1601.0).epsilon(1e-12));
  CHECK(samples[0].displacement[2 * 18 + 1] == doctest::Approx(154.0 / 1601.0).epsilon(1e-12));
}

TEST_CASE("training set: paths are relative to the set file, not the working directory") {
  const auto dir = mien::test::temp_dir("trainingset-relative");
  fs::create_directories(dir / "sets" / "faces");
  mien::write_annotation(dir / "sets" / "faces" / "n.json", {face(3), {}});
  mien::write_annotation(dir / "sets" / "faces" / "s.json", {face(3, 1.0), {}});
  write_text(dir / "sets" / "set.json", R"({
    "format": "mien-trainingset", "version": 1,
    "emotions": ["happy","sad","angry","fear","surprised","disgusted"], "schema": "fcp30",
    "subjects": [ { "id": "c", "neutral": "faces/n.json",
                    "expressive": [ { "annotation": "faces/s.json", "emotion": [0,0,0,0,0,1] } ] } ] })");
  const auto set = mien::read_training_set(dir / "sets" / "set.json");
  CHECK(set.subjects[0].neutral.points == face(3));
  CHECK(set.training_samples().size() == 1);
}

TEST_CASE("training set: absolute paths in memory are written relative to the set, and the folder can move") {
  const auto dir = mien::test::temp_dir("trainingset-abs");
  fs::create_directories(dir / "work" / "faces");
  mien::TrainingSet set;
  mien::Subject s;
  s.id = "c";
  s.neutral_path = dir / "work" / "faces" / "n.fcp.json";                   // absolute, as the app keeps them
  s.neutral = {face(3), dir / "work" / "faces" / "n.jpg"};                  // absolute photo
  mien::ExpressiveEntry e;
  e.annotation_path = dir / "work" / "faces" / "s.fcp.json";
  e.annotation = {face(3, 1.0), dir / "work" / "faces" / "s.jpg"};
  e.emotion = {0, 0, 0, 0, 0, 1};
  e.labelled = true;
  s.expressive.push_back(e);
  set.subjects.push_back(s);
  mien::Subject inline_subject;
  inline_subject.id = "d";
  inline_subject.neutral = {face(4), dir / "work" / "d.jpg"};              // inline, absolute photo
  set.subjects.push_back(inline_subject);
  mien::write_training_set(dir / "work" / "set.json", set);

  const std::string text = mien::read_file(dir / "work" / "set.json");
  CHECK(text.find("\"neutral\": \"faces/n.fcp.json\"") != std::string::npos);
  CHECK(text.find("\"annotation\": \"faces/s.fcp.json\"") != std::string::npos);
  CHECK(text.find("\"image\": \"d.jpg\"") != std::string::npos);
  CHECK(text.find(dir.string()) == std::string::npos);  // no absolute path anywhere
  CHECK(mien::read_annotation(dir / "work" / "faces" / "n.fcp.json").image == fs::path("n.jpg"));

  // Moved as a folder, it still reads, and the paths resolve inside the new place.
  fs::rename(dir / "work", dir / "moved");
  const mien::TrainingSet back = mien::read_training_set(dir / "moved" / "set.json");
  CHECK(back.subjects[0].neutral_path == fs::path("faces/n.fcp.json"));
  CHECK(back.subjects[0].neutral.points == face(3));
  CHECK(back.subjects[0].expressive[0].annotation.points == face(3, 1.0));
  CHECK(back.subjects[1].neutral.image == fs::path("d.jpg"));
  CHECK(back.training_samples().size() == 1);

  // A set naming an annotation by an absolute path is read too (older files, hand-made ones).
  write_text(dir / "abs.json", R"({
    "format": "mien-trainingset", "version": 1,
    "emotions": ["happy","sad","angry","fear","surprised","disgusted"], "schema": "fcp30",
    "subjects": [ { "id": "c", "neutral": ")" + (dir / "moved" / "faces" / "n.fcp.json").string() + R"(" } ] })");
  CHECK(mien::read_training_set(dir / "abs.json").subjects[0].neutral.points == face(3));
}

TEST_CASE("training set: bad files name the file and the JSON entry") {
  const auto dir = mien::test::temp_dir("trainingset-errors");
  const std::string head = R"({"format":"mien-trainingset","version":1,)";
  auto check_file = [&](const std::string& body, const std::string& expected) {
    write_text(dir / "bad.json", body);
    CHECK_THROWS_WITH_AS(mien::read_training_set(dir / "bad.json"),
                         doctest::Contains(((dir / "bad.json").string() + ": " + expected).c_str()), mien::FileError);
  };
  CHECK_THROWS_WITH_AS(mien::read_training_set(dir / "missing.json"), doctest::Contains("missing.json: cannot open"),
                       mien::FileError);
  check_file(head + R"("subjects":[)", "not valid JSON");
  check_file(R"({"format":"mien-model","version":1})", "format: is 'mien-model', expected \"mien-trainingset\"");
  check_file(head + R"("emotions":["sad","happy","angry","fear","surprised","disgusted"]})", "emotions[0]: expected \"happy\"");
  check_file(head + R"("subjects":[{"id":"a","neutral":"nowhere.json"}]})", "subjects[0].neutral: ");
  check_file(head + R"("subjects":[{"id":"a","neutral":{"points":[[1,2]]}},{"id":"a","neutral":{"points":[]}}]})",
             "subjects[1]: duplicate id 'a'");
  check_file(head + R"("subjects":[{"id":"a","neutral":{"points":[[1,2]]},"expressive":[{"annotation":{"points":[]},"emotion":[1,0]}]}]})",
             "subjects[0].expressive[0].emotion: expected a list of 6, got 2 entries");
  check_file(head + R"("subjects":[{"id":"a","neutral":{"points":[[1,null]]}}]})",
             "subjects[0].neutral.points[0][1]: expected a number, got null");
  check_file(head + R"("samples":[{"emotion":[1,0,0,0,0,0],"displacement":[1,2,3],"origin":"measured"}]})",
             "samples[0].displacement: expected a list of 60, got 3 entries");
  std::string zeros = "0";
  for (int i = 1; i < 60; ++i) zeros += ",0";
  check_file(head + R"("samples":[{"emotion":[1,0,0,0,0,0],"displacement":[)" + zeros + R"(],"origin":"guessed"}]})",
             "samples[0]: \"origin\" must be \"measured\" or \"authored\"");
  check_file(head + R"("samples":[{"emotion":[1,0,0,0,0,0],"displacement":[)" + zeros + R"(,1e999],"origin":"measured"}]})",
             "not valid JSON");  // 1e999 overflows: nlohmann refuses it while parsing

  // A missing annotation file: both the set and the annotation are named.
  write_text(dir / "set.json", head + R"("subjects":[{"id":"a","neutral":"gone.json"}]})");
  CHECK_THROWS_WITH_AS(mien::read_training_set(dir / "set.json"), doctest::Contains("gone.json: cannot open"),
                       mien::FileError);
}

TEST_CASE("training set: incomplete or degenerate labelled entries are DataErrors naming the entry") {
  const auto dir = mien::test::temp_dir("trainingset-incomplete");
  mien::TrainingSet set = example_set();
  set.subjects[1].expressive[0].annotation.points.resize(12);
  mien::write_training_set(dir / "set.json", set);
  const auto read = mien::read_training_set(dir / "set.json");  // partial annotations are fine on disk
  CHECK_THROWS_WITH_AS(read.training_samples(),
                       doctest::Contains(((dir / "set.json").string() +
                                          ": subjects[1].expressive[0]: annotation has 12 of 30 points (subject \"ben\")")
                                             .c_str()),
                       mien::DataError);
  // Unlabelled, an incomplete annotation is simply not used.
  set.subjects[1].expressive[0].labelled = false;
  CHECK(set.training_samples().size() == 2);

  set = example_set();
  set.subjects[0].neutral.points.resize(29);
  CHECK_THROWS_WITH_AS(set.training_samples(), doctest::Contains("subjects[0].neutral: annotation has 29 of 30 points"),
                       mien::DataError);

  set = example_set();
  set.subjects[0].expressive[0].annotation.points[14] = set.subjects[0].expressive[0].annotation.points[12];
  CHECK_THROWS_WITH_AS(set.training_samples(), doctest::Contains("subjects[0].expressive[0] (subject \"anna\"): face frame"),
                       mien::DataError);
}

TEST_CASE("training set: an implausible displacement is a DataError naming the entry and the point") {
  const auto dir = mien::test::temp_dir("trainingset-implausible");
  mien::TrainingSet set = example_set();
  set.samples[0].displacement[2 * 24 + 1] = 1e308;  // far beyond any face: refused on reading, naming the field
  mien::write_training_set(dir / "set.json", set);
  CHECK_THROWS_WITH_AS(mien::read_training_set(dir / "set.json"),
                       doctest::Contains("set.json: samples[0].displacement[49]: is 1e+308, outside [-1000, 1000]"),
                       mien::FileError);
  set.samples[0].displacement[2 * 24 + 1] = 5.0;  // a typo'd lower-lip y: readable, refused for training
  mien::write_training_set(dir / "set.json", set);
  const auto read = mien::read_training_set(dir / "set.json");
  CHECK_THROWS_WITH_AS(read.training_samples(), doctest::Contains("samples[0]: displacement of point 24 (y)"),
                       mien::DataError);
  set.samples[0].displacement[2 * 24 + 1] = 1.9;  // large, but within the bound
  mien::write_training_set(dir / "set.json", set);
  CHECK(mien::read_training_set(dir / "set.json").training_samples().size() == 3);
}
