// Smile-transfer evaluation: metrics, folds, predictors (evaluation.h).

#include <cmath>
#include <set>

#include "mien/error.h"
#include "mien/evaluation.h"
#include "mien/face_frame.h"
#include "mien/face_set.h"
#include "mien/model_additive.h"
#include "test_common.h"

namespace {

using mien::FaceFrame;
using mien::Shape;
using mien::SmilePair;
using mien::Vec2;

// A face-like template in normalized units: inner eye corners at (-0.5, 1), (0.5, 1).
Shape template_normalized() {
  Shape s(30);
  for (int i = 0; i < 10; ++i) s[static_cast<std::size_t>(i)] = {-1.0 + 0.22 * i, 1.35 + 0.03 * (i % 3)};  // brows
  const double ex[8] = {-1.1, -0.8, -0.5, -0.8, 0.5, 0.8, 1.1, 0.8};
  const double ey[8] = {1.0, 1.1, 1.0, 0.92, 1.0, 1.1, 1.0, 0.92};
  for (int i = 0; i < 8; ++i) s[static_cast<std::size_t>(10 + i)] = {ex[i], ey[i]};
  for (int i = 0; i < 12; ++i) {
    const double a = 2.0 * M_PI * i / 12.0;
    s[static_cast<std::size_t>(18 + i)] = {0.6 * std::cos(a) * (i < 8 ? 1.0 : 0.6), -0.55 + 0.2 * std::sin(a)};
  }
  return s;
}

// A smile in normalized units: corners up and out, lips a little; frame points fixed.
std::vector<double> smile_displacement(double k) {
  std::vector<double> d(60, 0.0);
  d[2 * 18] = -0.06 * k, d[2 * 18 + 1] = 0.12 * k;
  d[2 * 22] = 0.06 * k, d[2 * 22 + 1] = 0.12 * k;
  d[2 * 24 + 1] = -0.04 * k;
  d[2 * 2 + 1] = 0.02 * k;
  return d;
}

FaceFrame photo(double x, double y, double base, double theta) {
  FaceFrame f;
  f.origin = {x, y};
  f.base = base;
  f.theta = theta;
  return f;
}

Shape place(const Shape& normalized, const FaceFrame& f) { return f.from_normalized(normalized); }

Shape add(const Shape& s, const std::vector<double>& d) {
  Shape out = s;
  for (std::size_t i = 0; i < s.size(); ++i) out[i] += Vec2(d[2 * i], d[2 * i + 1]);
  return out;
}

// Subject i smiles with strength k_i, photographed at varied position, size and tilt
// (different for the neutral and the smile photo).
std::vector<SmilePair> population(const std::vector<double>& strengths, bool vary_tilt = true,
                                  bool vary_size = true) {
  std::vector<SmilePair> out;
  const Shape t = template_normalized();
  for (std::size_t i = 0; i < strengths.size(); ++i) {
    const double u = static_cast<double>(i);
    const FaceFrame n = photo(300 + 7 * u, 340 - 3 * u, vary_size ? 60 + 4 * u : 60, vary_tilt ? 0.02 * u - 0.1 : 0);
    const FaceFrame s = photo(310 - 2 * u, 330 + 5 * u, vary_size ? 66 - 3 * u : 60, vary_tilt ? 0.15 - 0.03 * u : 0);
    char id[24];
    std::snprintf(id, sizeof id, "%03zu", i);
    out.push_back({id, place(t, n), place(add(t, smile_displacement(strengths[i])), s)});
  }
  return out;
}

double max_of(const std::vector<std::vector<double>>& rows) {
  double m = 0.0;
  for (const auto& r : rows)
    for (double v : r) m = std::max(m, v);
  return m;
}

const mien::PredictorResult& find(const std::vector<mien::PredictorResult>& rs, const std::string& name) {
  for (const auto& r : rs)
    if (r.name == name) return r;
  FAIL("no predictor " << name);
  return rs.front();
}

}  // namespace

TEST_CASE("smile_frame_errors: truth gives 0, a known offset its exact distance, invariant to the photo") {
  const Shape t = template_normalized();
  const Shape real = place(t, photo(200, 250, 50, 0.0));
  for (double e : mien::smile_frame_errors(real, real)) CHECK(e == 0.0);
  Shape off = real;
  off[20] += Vec2(3.0, 4.0);  // 5 px at base 50 px = 0.1 base
  const auto e = mien::smile_frame_errors(off, real);
  CHECK(e[20] == doctest::Approx(0.1).epsilon(1e-12));
  for (std::size_t i = 0; i < e.size(); ++i)
    if (i != 20) CHECK(e[i] < 1e-12);
  // The same prediction seen in another photo (moved, scaled, rotated): same errors.
  const FaceFrame a = FaceFrame::of(off);
  const FaceFrame b = photo(90, 400, 80, 0.3);
  const auto e2 = mien::smile_frame_errors(b.from_normalized(a.to_normalized(off)), real);
  for (std::size_t i = 0; i < e.size(); ++i) CHECK(std::abs(e2[i] - e[i]) < 1e-9);
  CHECK_THROWS_AS(mien::smile_frame_errors(Shape(29), real), mien::DataError);
}

TEST_CASE("summarize_errors and quantile: known answers") {
  std::vector<double> a(30, 0.1), b(30, 0.2);
  for (int i = 18; i < 30; ++i) a[static_cast<std::size_t>(i)] = 0.3;
  const auto s = mien::summarize_errors({a, b});
  CHECK(s.subjects == 2);
  CHECK(s.mean == doctest::Approx(11.4 / 60.0).epsilon(1e-12));
  CHECK(s.median == doctest::Approx(0.2).epsilon(1e-12));
  CHECK(s.p95 == doctest::Approx(0.3).epsilon(1e-12));
  CHECK(s.mouth == doctest::Approx(0.25).epsilon(1e-12));
  CHECK(s.brows == doctest::Approx(0.15).epsilon(1e-12));
  CHECK(s.eyes == doctest::Approx(0.15).epsilon(1e-12));
  CHECK(mien::quantile({4, 1, 3, 2}, 0.5) == doctest::Approx(2.5));
  CHECK(mien::quantile({4, 1, 3, 2}, 0.95) == doctest::Approx(3.85));
  CHECK(mien::quantile({7}, 0.95) == 7.0);
  CHECK_THROWS_AS(mien::quantile({}, 0.5), mien::DataError);
  CHECK(mien::summarize_errors({}).subjects == 0);
  CHECK(mien::format_summary_line("paper", s) ==
        "predictor=paper subjects=2 mean=0.1900 median=0.2000 p95=0.3000 mouth=0.2500 brows=0.1500 eyes=0.1500");
}

TEST_CASE("assign_folds_by_subject: every subject in exactly one fold, balanced, never in train and test") {
  auto pairs = population({1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1});
  pairs.push_back(pairs[3]);  // the same subject twice (e.g. two smiles): must share a fold
  const auto folds = mien::assign_folds_by_subject(pairs, 4);
  REQUIRE(folds.size() == pairs.size());
  CHECK(folds.back() == folds[3]);
  std::vector<int> count(4, 0);
  for (std::size_t i = 0; i + 1 < pairs.size(); ++i) ++count[static_cast<std::size_t>(folds[i])];
  CHECK(count == std::vector<int>{3, 3, 3, 2});
  for (int f = 0; f < 4; ++f) {
    std::set<std::string> train, test;
    for (std::size_t i = 0; i < pairs.size(); ++i) (folds[i] == f ? test : train).insert(pairs[i].subject);
    for (const auto& id : test) CHECK(train.count(id) == 0);
  }
  CHECK_THROWS_AS(mien::assign_folds_by_subject(pairs, 1), mien::DataError);
  CHECK_THROWS_AS(mien::assign_folds_by_subject(pairs, 12), mien::DataError);
}

TEST_CASE("paper predictor: exact when everyone smiles alike, whatever the photos, none = the smile itself") {
  const auto pairs = population({1, 1, 1, 1, 1, 1});
  const auto rs = mien::evaluate_cross_validation(
      pairs, {mien::none_predictor(), mien::paper_predictor(), mien::paper_no_standardize_predictor(),
              mien::paper_no_rotation_predictor(), mien::paper_no_scale_predictor()},
      3);
  CHECK(max_of(find(rs, "paper").per_subject) < 1e-12);
  CHECK(max_of(find(rs, "paper-no-standardize").per_subject) < 1e-12);
  // none: the distance is the smile's own displacement, e.g. a mouth corner moves
  // |(0.06, 0.12)| base.
  const auto& none = find(rs, "none");
  CHECK(none.summary.subjects == 6);
  CHECK(none.per_subject[0][18] == doctest::Approx(std::hypot(0.06, 0.12)).epsilon(1e-12));
  CHECK(none.per_subject[0][0] < 1e-12);
  // Tilted and resized photos: frames without rotation or scale get it wrong. Without
  // rotation only to second order: the mean of the tilt-induced motions is nearly a rigid
  // rotation of the whole face, which the predicted smile's own frame takes out again.
  CHECK(find(rs, "paper-no-rotation").summary.mean > 1e-4);
  CHECK(find(rs, "paper-no-rotation").summary.mean < 0.1 * find(rs, "none").summary.mean);
  CHECK(find(rs, "paper-no-scale").summary.mean > 1e-3);
  // ...and right when nothing is tilted or resized.
  const auto level = mien::evaluate_cross_validation(population({1, 1, 1, 1}, false, false),
                                                     {mien::paper_no_rotation_predictor(), mien::paper_no_scale_predictor()}, 2);
  CHECK(max_of(level[0].per_subject) < 1e-12);
  CHECK(max_of(level[1].per_subject) < 1e-12);
}

TEST_CASE("paper predictor: error is exactly |k - mean k| times the mean smile, per point") {
  const auto train = population({0.5, 1.0, 1.5});
  auto test = population({0.5, 1.0, 1.5, 2.0});
  test = {test[3]};
  test[0].subject = "test";
  const auto rs = mien::evaluate_split(train, test, {mien::paper_predictor()});
  // Train mean strength 1.0, test strength 2.0: off by one whole smile.
  CHECK(rs[0].per_subject[0][22] == doctest::Approx(std::hypot(0.06, 0.12)).epsilon(1e-10));
  CHECK(rs[0].per_subject[0][24] == doctest::Approx(0.04).epsilon(1e-10));
  CHECK_THROWS_AS(mien::evaluate_split(train, train, {mien::paper_predictor()}), mien::DataError);
}

TEST_CASE("measured_happy_degrees: quintile groups by strength, strongest = 1.0") {
  std::vector<std::vector<double>> ds;
  for (double k : {0.3, 1.0, 0.1, 0.7, 0.5, 0.9, 0.2, 0.6, 0.8, 0.4}) ds.push_back(smile_displacement(k));
  CHECK(mien::smile_strength(ds[1]) == doctest::Approx(std::hypot(0.06, 0.12)).epsilon(1e-12));
  const auto deg = mien::measured_happy_degrees(ds);
  REQUIRE(deg.size() == 5);
  const double expect_k[5] = {0.95, 0.75, 0.55, 0.35, 0.15};  // pairs of strengths, strongest first
  for (std::size_t g = 0; g < 5; ++g) {
    CHECK(deg[g].emotion[0] == doctest::Approx(1.0 - 0.1 * static_cast<double>(g)));
    for (std::size_t e = 1; e < 6; ++e) CHECK(deg[g].emotion[e] == 0.0);
    const auto want = smile_displacement(expect_k[g]);
    for (std::size_t c = 0; c < 60; ++c) CHECK(deg[g].displacement[c] == doctest::Approx(want[c]).epsilon(1e-12));
  }
  CHECK_THROWS_AS(mien::measured_happy_degrees({ds[0], ds[1], ds[2], ds[3]}), mien::DataError);
}

TEST_CASE("best_happy_degree finds the degree of a smile the model can make") {
  std::vector<mien::TrainingSample> samples;
  for (double t : {1.0, 0.9, 0.8, 0.7, 0.6}) {
    mien::TrainingSample s;
    s.emotion = {t, 0, 0, 0, 0, 0};
    s.displacement = smile_displacement(t * t);  // non-linear in the degree
    samples.push_back(s);
  }
  auto r = mien::AdditiveModel::train(samples, std::nullopt, "test");
  const Shape t = template_normalized();
  const Shape neutral = place(t, photo(300, 300, 60, 0.05));
  const Shape real = r.model->synthesize(neutral, {0.8437, 0, 0, 0, 0, 0});
  CHECK(mien::best_happy_degree(*r.model, neutral, real) == doctest::Approx(0.8437).epsilon(1e-6));
}

TEST_CASE("London smiles: none, paper and the reach of the additive model agree with the measured figures") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const auto pairs = mien::smile_pairs(mien::FaceSet::load(*data / "london"), "dlib");
  CHECK(pairs.size() == 69);
  const auto rs = mien::evaluate_cross_validation(
      pairs, {mien::none_predictor(), mien::paper_predictor(), mien::model_best_degree_predictor("additive")}, 10);
  const auto& none = find(rs, "none").summary;
  const auto& paper = find(rs, "paper").summary;
  const auto& reach = find(rs, "additive@best-degree").summary;
  // Measured (docs/evaluation.md, 10 folds): none mouth 0.1212, paper 0.0821,
  // additive@best-degree 0.0595. `none` does not depend on the folds at all.
  CHECK(none.subjects == 69);
  CHECK(none.mouth == doctest::Approx(0.1212).epsilon(0.0005 / 0.1212));
  CHECK(paper.mouth == doctest::Approx(0.0821).epsilon(0.001 / 0.0821));
  CHECK(reach.mouth == doctest::Approx(0.0595).epsilon(0.002 / 0.0595));
  CHECK(paper.mouth < none.mouth);
  CHECK(reach.mouth < paper.mouth);
}
