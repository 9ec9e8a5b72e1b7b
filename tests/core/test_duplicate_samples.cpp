// Samples sharing an emotion vector: found, described, averaged, and trained on by
// every model kind (duplicate_samples.h, train_model with average_duplicates).
#include <cmath>

#include "mien/duplicate_samples.h"
#include "mien/error.h"
#include "mien/face_frame.h"
#include "mien/face_set.h"
#include "mien/model.h"
#include "test_common.h"

namespace {

using mien::EmotionVector;
using mien::TrainingSample;

EmotionVector happy(double v) { return {v, 0, 0, 0, 0, 0}; }
EmotionVector sad(double v) { return {0, v, 0, 0, 0, 0}; }

TrainingSample sample(EmotionVector e, std::vector<double> d, std::string source, std::string origin = "annotated") {
  return {e, std::move(d), std::move(source), std::move(origin)};
}

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

}  // namespace

TEST_CASE("duplicate samples: groups of two or more at one emotion vector, neutral never grouped") {
  const std::vector<TrainingSample> s = {
      sample(happy(1), {1, 0}, "a.json"),  sample(sad(1), {0, 1}, "b.json"),
      sample(happy(1), {3, 0}, "c.json"),  sample({}, {0, 0}, "n1.json"),
      sample({}, {0, 0}, "n2.json"),        sample(happy(1), {5, 6}, "samples[0] (measured)", "measured"),
      sample(happy(0.5), {1, 1}, "d.json")};
  const auto groups = mien::find_duplicate_samples(s);
  REQUIRE(groups.size() == 1);
  CHECK(groups[0].emotion == happy(1));
  CHECK(groups[0].members == std::vector<std::size_t>{0, 2, 5});
  CHECK(groups[0].photos == 2);
  CHECK(mien::describe_averaging(groups[0]) == "2 photos and 1 derived sample labelled happy=1 averaged into one sample");
  CHECK(mien::find_duplicate_samples({s[0], s[1], s[6]}).empty());

  const auto merged = mien::average_duplicate_samples(s);
  REQUIRE(merged.size() == 5);  // the group's three became one, at the first's place
  CHECK(merged[0].emotion == happy(1));
  CHECK(merged[0].displacement == std::vector<double>{3, 2});  // (1+3+5)/3, (0+0+6)/3
  CHECK(merged[0].source == "mean of a.json, c.json, samples[0] (measured)");
  CHECK(merged[0].origin == "annotated+measured");
  CHECK(merged[1].source == "b.json");
  CHECK(merged[2].source == "n1.json");  // neutral samples untouched
  CHECK(merged[3].source == "n2.json");
  CHECK(merged[4].source == "d.json");
}

TEST_CASE("duplicate samples: three photos alone read as photos, sizes that differ are a DataError") {
  const std::vector<TrainingSample> s = {sample(happy(1), {1}, "x"), sample(happy(1), {2}, "y"),
                                         sample(happy(1), {3}, "z")};
  const auto groups = mien::find_duplicate_samples(s);
  REQUIRE(groups.size() == 1);
  CHECK(mien::describe_averaging(groups[0]) == "3 photos labelled happy=1 averaged into one sample");
  const auto merged = mien::average_duplicate_samples(s);
  REQUIRE(merged.size() == 1);
  CHECK(merged[0].origin == "annotated");
  CHECK(merged[0].displacement == std::vector<double>{2});
  CHECK_THROWS_WITH_AS(mien::average_duplicate_samples({sample(sad(1), {1, 2}, "p"), sample(sad(1), {1}, "q")}),
                       doctest::Contains("q has 1 displacement values"), mien::DataError);
}

// The case: three London subjects' smiles, all labelled happy=1. Refused by
// every kind without averaging; with it, every kind trains and at happy=1 gives the
// mean of the three smiles' displacements (each kind interpolates its training input).
TEST_CASE("duplicate samples: three London smiles labelled happy=1 train every kind to their mean") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const mien::FaceSet set = mien::FaceSet::load(*data / "london");
  std::vector<TrainingSample> samples;
  std::vector<double> mean;
  for (const std::string subject : {"001", "002", "004"}) {
    const auto* n = set.find(subject, "neutral", "dlib");
    const auto* e = set.find(subject, "smile", "dlib");
    REQUIRE(n);
    REQUIRE(e);
    auto d = mien::normalized_displacement(n->points, e->points);
    if (mean.empty()) mean.assign(d.size(), 0.0);
    for (std::size_t k = 0; k < d.size(); ++k) mean[k] += d[k] / 3.0;
    samples.push_back(sample(happy(1), d, subject + "_smile.fcp.json"));
  }
  for (const std::string kind : {"rbn1", "rbn2", "additive"}) {
    CAPTURE(kind);
    mien::TrainOptions options;
    options.kind = kind;
    CHECK_THROWS_WITH_AS(mien::train_model(samples, options), doctest::Contains("average"), mien::DataError);
    options.average_duplicates = true;
    const mien::TrainResult r = mien::train_model(samples, options);
    CHECK(r.samples == 1);
    REQUIRE(!r.notes.empty());
    CHECK(r.notes.front() == "3 photos labelled happy=1 averaged into one sample");
    // Interpolation at the training input: float rounding of a small solve only.
    CHECK(max_abs_diff(r.model->displacement_vector(happy(1)), mean) < 1e-9);
    const auto zero = r.model->displacement_vector({});
    CHECK(max_abs_diff(zero, std::vector<double>(zero.size(), 0.0)) == 0.0);
  }
}
