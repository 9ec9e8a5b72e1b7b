// RBN1 / RBN2 models: training, the neutral face, the paper's behaviours, model files.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <random>

#include <nlohmann/json.hpp>

#include "mien/error.h"
#include "mien/evaluation.h"
#include "mien/face_frame.h"
#include "mien/face_set.h"
#include "mien/model.h"
#include "mien/model_rbf.h"
#include "mien/paths.h"
#include "mien/training_set.h"
#include "test_common.h"
#include "core/emotion_vectors.h"

namespace {

using mien::EmotionVector;
using mien::TrainingSample;

constexpr std::size_t kOutputs = 60;

/// One smooth prototype displacement per emotion (base units, ~0.1), seeded.
std::vector<std::vector<double>> prototypes(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  std::vector<std::vector<double>> p(6, std::vector<double>(kOutputs));
  for (auto& v : p)
    for (double& x : v) x = u(rng);
  return p;
}

using mien::test::single;

/// The paper's RBN1 set: 6 emotions x degrees 1.0 ... 0.6; displacement = curve(d) * P_e
/// with a non-linear degree curve, as expressions are ("not a linear process").
std::vector<TrainingSample> degree_samples(unsigned seed = 1) {
  const auto p = prototypes(seed);
  std::vector<TrainingSample> s;
  for (std::size_t e = 0; e < 6; ++e)
    for (int k = 0; k < 5; ++k) {
      const double d = 1.0 - 0.1 * k;
      TrainingSample t;
      t.emotion = single(e, d);
      t.displacement.resize(kOutputs);
      for (std::size_t c = 0; c < kOutputs; ++c) t.displacement[c] = std::pow(d, 1.5) * p[e][c];
      t.origin = e == 0 ? "measured" : "authored";  // what the model file counts
      t.source = "samples[" + std::to_string(s.size()) + "] (" + t.origin + ")";
      s.push_back(t);
    }
  return s;
}

/// The paper's RBN2 set: one sample per emotion at 1.0.
std::vector<TrainingSample> full_samples(unsigned seed = 1) {
  std::vector<TrainingSample> out;
  for (const TrainingSample& t : degree_samples(seed))
    if (std::find(t.emotion.begin(), t.emotion.end(), 1.0) != t.emotion.end()) out.push_back(t);
  return out;
}

mien::TrainResult train(const std::vector<TrainingSample>& s, const std::string& kind) {
  mien::TrainOptions o;
  o.kind = kind;
  return mien::train_model(s, o, "test");
}

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

/// RMS distance of a set of outputs from their mean (base units, whole 60-vector).
double spread(const std::vector<std::vector<double>>& outs) {
  std::vector<double> mean(outs.front().size(), 0.0);
  for (const auto& o : outs)
    for (std::size_t i = 0; i < o.size(); ++i) mean[i] += o[i] / static_cast<double>(outs.size());
  double s = 0.0;
  for (const auto& o : outs) s += std::pow(distance(o, mean), 2);
  return std::sqrt(s / static_cast<double>(outs.size()));
}

/// Random mixtures: two or three emotions active, each in [0.5, 1].
std::vector<EmotionVector> random_mixtures(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> strength(0.5, 1.0);
  std::uniform_int_distribution<int> pick(0, 5), how_many(2, 3);
  std::vector<EmotionVector> out;
  while (static_cast<int>(out.size()) < count) {
    EmotionVector e{};
    const int k = how_many(rng);
    int active = 0;
    while (active < k) {
      const int i = pick(rng);
      if (e[static_cast<std::size_t>(i)] == 0.0) {
        e[static_cast<std::size_t>(i)] = strength(rng);
        ++active;
      }
    }
    out.push_back(e);
  }
  return out;
}

std::string write_model_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p.string();
}

}  // namespace

TEST_CASE("model: rbn1 reproduces all 30 degree samples and knows the neutral face") {
  const auto samples = degree_samples();
  const auto r = train(samples, "rbn1");
  REQUIRE(r.model);
  CHECK(r.model->kind() == "rbn1");
  CHECK(r.samples == 30);
  CHECK(r.report.sigma == 0.5);  // the paper's
  const auto& m = dynamic_cast<const mien::RbfModel&>(*r.model);
  CHECK(m.network().centre_count() == 31);  // + the neutral at the zero vector
  for (const TrainingSample& s : samples) {
    CAPTURE(s.source);
    CHECK(distance(r.model->displacement_vector(s.emotion), s.displacement) < 1e-9);
  }
  CHECK(r.report.max_training_error < 1e-9);
  MESSAGE("rbn1 (synthetic prototypes): cond " << r.report.condition_number << ", max training error "
                                               << r.report.max_training_error << " base");

  // All sliders at zero: exactly zero, every coordinate, bit for bit.
  for (double v : r.model->displacement_vector(EmotionVector{})) CHECK(v == 0.0);
}

TEST_CASE("model: rbn2 trains on the six full-strength samples only") {
  const auto r = train(degree_samples(), "rbn2");
  CHECK(r.samples == 6);
  CHECK(r.report.sigma == 1.0);
  REQUIRE(!r.notes.empty());
  CHECK(r.notes.back().find("skipped 24 of 30") != std::string::npos);
  for (const TrainingSample& s : full_samples())
    CHECK(distance(r.model->displacement_vector(s.emotion), s.displacement) < 1e-12);
  for (double v : r.model->displacement_vector(EmotionVector{})) CHECK(v == 0.0);
}

TEST_CASE("model: standard values are the per-coordinate population spread, 1 where nothing moves") {
  auto samples = full_samples();
  for (auto& s : samples) s.displacement[7] = 0.0;  // a coordinate no sample moves
  const auto r = train(samples, "rbn2");
  const auto& m = dynamic_cast<const mien::RbfModel&>(*r.model);
  double mean = 0.0, var = 0.0;
  for (const auto& s : samples) mean += s.displacement[3] / 6.0;
  for (const auto& s : samples) var += std::pow(s.displacement[3] - mean, 2) / 6.0;
  CHECK(m.standard_values()(3) == doctest::Approx(std::sqrt(var)).epsilon(1e-14));
  CHECK(m.standard_values()(7) == 1.0);
  // The network is trained on standardized displacements: its weights are O(1).
  CHECK(m.network().weights().cwiseAbs().maxCoeff() > 0.3);
}

TEST_CASE("model: rbn2 responds to a mixture, and the response moves with the mix") {
  const auto r = train(full_samples(), "rbn2");
  const auto happy = r.model->displacement_vector(single(0, 1.0));
  const auto sad = r.model->displacement_vector(single(1, 1.0));
  const double parts = distance(happy, sad);
  EmotionVector mix{};
  mix[0] = 1.0;
  mix[1] = 1.0;
  const auto both = r.model->displacement_vector(mix);
  CHECK(distance(both, happy) > 0.2 * parts);
  CHECK(distance(both, sad) > 0.2 * parts);
  // Along happy = 1 - t, sad = t the output travels from happy to sad: its distance to
  // happy grows and its distance to sad shrinks at every step.
  double last_to_happy = -1.0, last_to_sad = 1e9;
  for (int k = 0; k <= 10; ++k) {
    const double t = k / 10.0;
    EmotionVector e{};
    e[0] = 1.0 - t;
    e[1] = t;
    const auto out = r.model->displacement_vector(e);
    CHECK(distance(out, happy) > last_to_happy);
    CHECK(distance(out, sad) < last_to_sad);
    last_to_happy = distance(out, happy);
    last_to_sad = distance(out, sad);
  }
}

TEST_CASE("model: rbn1 responds less to mixtures than to degrees or than rbn2 (synthetic set)") {
  // Measured relation (the paper: RBN1 "constantly gives a particular set of 60-element
  // output for all mixed inputs"): the spread (RMS distance from their mean) of rbn1's
  // outputs over 500 random mixtures, against the spread over the 30 single-emotion
  // degrees and against rbn2 on the same mixtures. Measured: 0.23 vs 0.31 and 0.33 base.
  const auto samples = degree_samples();
  const auto rbn1 = train(samples, "rbn1");
  const auto rbn2 = train(full_samples(), "rbn2");
  std::vector<std::vector<double>> degrees, mixed1, mixed2;
  for (const auto& s : samples) degrees.push_back(rbn1.model->displacement_vector(s.emotion));
  for (const auto& e : random_mixtures(500, 3)) {
    mixed1.push_back(rbn1.model->displacement_vector(e));
    mixed2.push_back(rbn2.model->displacement_vector(e));
  }
  const double deg = spread(degrees), mix1 = spread(mixed1), mix2 = spread(mixed2);
  MESSAGE("spread over single-emotion degrees (rbn1): " << deg << " base; over 500 mixtures: rbn1 " << mix1
                                                        << ", rbn2 " << mix2);
  CHECK(mix1 < 0.8 * deg);
  CHECK(mix1 < 0.8 * mix2);
}

TEST_CASE("model: the bundled rbn1 does not blend mixtures, the bundled rbn2 does") {
  // On the bundled models (default training set). Two measurements:
  // 1. spread over 500 random mixtures vs over the 30 degrees (rbn1) and vs rbn2:
  //    measured 0.41 vs 0.53 and 0.66 base: rbn1 responds less, but is not constant;
  // 2. along the path (1 - t) e_a + t e_b for all 15 pairs, the excursion
  //    (|o - A| + |o - B| - |A - B|) / |A - B| (0 = on the segment between the parts):
  //    rbn1 mean 1.4 (its mixtures are far from both parts: the weights, up to 6e7 at
  //    cond 1.9e7, cancel only on the trained axes), rbn2 worst 0.08.
  const auto rbn1 = mien::load_model(mien::test::assets() / "models" / "rbn1.json");
  const auto rbn2 = mien::load_model(mien::test::assets() / "models" / "rbn2.json");
  std::vector<std::vector<double>> degrees, mixed1, mixed2;
  for (std::size_t e = 0; e < 6; ++e)
    for (int k = 0; k < 5; ++k) degrees.push_back(rbn1->displacement_vector(single(e, 1.0 - 0.1 * k)));
  for (const auto& e : random_mixtures(500, 3)) {
    mixed1.push_back(rbn1->displacement_vector(e));
    mixed2.push_back(rbn2->displacement_vector(e));
  }
  const double deg = spread(degrees), mix1 = spread(mixed1), mix2 = spread(mixed2);
  auto excursions = [](const mien::ExpressionModel& m) {
    std::vector<double> out;
    for (std::size_t a = 0; a < 6; ++a)
      for (std::size_t b = a + 1; b < 6; ++b) {
        const auto pa = m.displacement_vector(single(a, 1.0)), pb = m.displacement_vector(single(b, 1.0));
        double worst = 0.0;
        for (int k = 1; k < 10; ++k) {
          EmotionVector e{};
          e[a] = 1.0 - k / 10.0;
          e[b] = k / 10.0;
          const auto o = m.displacement_vector(e);
          worst = std::max(worst, (distance(o, pa) + distance(o, pb) - distance(pa, pb)) / distance(pa, pb));
        }
        out.push_back(worst);
      }
    return out;
  };
  const auto ex1 = excursions(*rbn1), ex2 = excursions(*rbn2);
  double mean1 = 0.0;
  for (double v : ex1) mean1 += v / static_cast<double>(ex1.size());
  const double worst2 = *std::max_element(ex2.begin(), ex2.end());
  MESSAGE("bundled: spread degrees " << deg << ", mixtures rbn1 " << mix1 << " rbn2 " << mix2
                                     << "; path excursion rbn1 mean " << mean1 << ", rbn2 worst " << worst2);
  CHECK(mix1 < 0.9 * deg);
  CHECK(mix1 < 0.75 * mix2);
  CHECK(mean1 > 1.0);
  CHECK(worst2 < 0.25);
}

TEST_CASE("model: contributions name every centre and sum to 1") {
  const auto r = train(full_samples(), "rbn2");
  const auto c = r.model->contributions(single(2, 1.0));
  REQUIRE(c.size() == 7);
  double sum = 0.0;
  for (const auto& [label, g] : c) sum += g;
  CHECK(sum == doctest::Approx(1.0).epsilon(1e-14));
  CHECK(c.back().first.find("neutral") != std::string::npos);
  CHECK(c[2].first.find("angry=1") != std::string::npos);
}

TEST_CASE("model: automatic sigma picks the table's best within the input distances") {
  mien::TrainOptions o;
  o.kind = "rbn1";
  o.auto_sigma = true;
  const auto r = mien::train_model(degree_samples(), o, "test");
  REQUIRE(r.sigma_search);
  CHECK(r.report.sigma == r.sigma_search->best_sigma);
  CHECK(r.report.sigma >= r.sigma_search->min_input_distance);
  CHECK(r.report.sigma <= r.sigma_search->max_input_distance);
  for (const auto& row : r.sigma_search->table)
    if (row.usable) CHECK(row.loo_rms >= r.sigma_search->best_loo_rms);
}

TEST_CASE("model: save and load give back the same model, bit for bit") {
  const auto dir = mien::test::temp_dir("model-io");
  for (const char* kind : {"rbn1", "rbn2"}) {
    CAPTURE(kind);
    const auto r = train(degree_samples(), kind);
    const auto path = dir / (std::string(kind) + ".json");
    mien::save_model(path, *r.model);
    const auto loaded = mien::load_model(path);
    CHECK(loaded->kind() == kind);
    for (const auto& e : random_mixtures(20, 4)) CHECK(loaded->displacement_vector(e) == r.model->displacement_vector(e));
    for (double v : loaded->displacement_vector(EmotionVector{})) CHECK(v == 0.0);
    const auto j = nlohmann::json::parse(mien::read_file(path));
    CHECK(j["format"] == "mien-model");
    CHECK(j["version"] == 1);
    CHECK(j["emotions"][5] == "disgusted");
    CHECK(j["training"]["source"] == "test");
    CHECK(j["training"].contains("trained"));
    if (std::string(kind) == "rbn1") {
      CHECK(j["training"]["origins"]["measured"] == 5);
      CHECK(j["training"]["origins"]["authored"] == 25);
    }
  }
}

TEST_CASE("model: synthesize with all-zero sliders gives back the neutral pixels exactly") {
  const auto r = train(full_samples(), "rbn2");
  mien::Shape neutral;
  for (int i = 0; i < 30; ++i) neutral.push_back({100.0 + 7.3 * i, 200.0 + 3.1 * (i % 7)});
  neutral[12] = {180.3, 210.7};
  neutral[14] = {240.9, 205.2};  // a tilted eye line: de-normalizing is not trivial
  CHECK(r.model->synthesize(neutral, EmotionVector{}) == neutral);
  CHECK(r.model->synthesize(neutral, single(0, 1.0)) != neutral);
}

TEST_CASE("model: training errors are DataErrors that name the samples") {
  using mien::DataError;
  auto dup = full_samples();
  dup.push_back(dup[0]);
  dup.back().source = "extra/happy.json";
  CHECK_THROWS_WITH_AS(train(dup, "rbn2"), doctest::Contains("extra/happy.json"), DataError);
  CHECK_THROWS_WITH_AS(train(dup, "rbn2"), doctest::Contains("same emotion vector"), DataError);

  mien::TrainOptions avg;
  avg.kind = "rbn2";
  avg.average_duplicates = true;
  dup.back().displacement.assign(kOutputs, 0.0);
  const auto averaged = mien::train_model(dup, avg, "test");
  std::vector<double> half = full_samples()[0].displacement;
  for (double& v : half) v *= 0.5;
  CHECK(distance(averaged.model->displacement_vector(single(0, 1.0)), half) < 1e-12);

  auto moving_neutral = full_samples();
  moving_neutral.push_back({EmotionVector{}, std::vector<double>(kOutputs, 0.01), "neutral.json"});
  CHECK_THROWS_WITH_AS(train(moving_neutral, "rbn1"), doctest::Contains("neutral.json: all sliders are zero"), DataError);

  CHECK_THROWS_WITH_AS(train(full_samples(), "rbn3"), doctest::Contains("valid: rbn1, rbn2"), DataError);
  CHECK_THROWS_AS(train({}, "rbn1"), DataError);

  mien::TrainOptions bad_sigma;
  bad_sigma.kind = "rbn1";
  bad_sigma.sigma = 0.0;
  CHECK_THROWS_WITH_AS(mien::train_model(degree_samples(), bad_sigma), doctest::Contains("sigma"), DataError);
  bad_sigma.sigma = -1.0;
  CHECK_THROWS_AS(mien::train_model(degree_samples(), bad_sigma), DataError);

  // Five smiles all labelled happy=1 average into one training point: automatic sigma
  // cannot leave one out, and says so in the user's counts (not "got 2", the network's).
  std::vector<TrainingSample> five_smiles;
  for (int k = 0; k < 5; ++k)
    five_smiles.push_back({single(0, 1.0), std::vector<double>(kOutputs, 0.01 * (k + 1)), "smile" + std::to_string(k)});
  mien::TrainOptions automatic;
  automatic.kind = "rbn1";
  automatic.auto_sigma = true;
  automatic.average_duplicates = true;
  CHECK_THROWS_WITH_AS(mien::train_model(five_smiles, automatic),
                       doctest::Contains("5 usable samples, all at happy=1 (averaged into 1)"), DataError);
  automatic.auto_sigma = false;
  automatic.sigma = 0.5;
  CHECK_NOTHROW(mien::train_model(five_smiles, automatic));

  std::vector<TrainingSample> mixtures_only = {{EmotionVector{0.5, 0.5, 0, 0, 0, 0}, std::vector<double>(kOutputs, 0.1), "m"}};
  CHECK_THROWS_WITH_AS(train(mixtures_only, "rbn2"), doctest::Contains("no usable samples"), DataError);

  auto short_one = full_samples();
  short_one[3].displacement.pop_back();
  CHECK_THROWS_WITH_AS(train(short_one, "rbn1"), doctest::Contains("59 displacement values"), DataError);
}

TEST_CASE("model: bad model files are FileErrors naming the file and the problem") {
  using mien::FileError;
  const auto dir = mien::test::temp_dir("model-bad");
  const auto r = train(full_samples(), "rbn2");
  const nlohmann::json good = r.model->to_json();
  auto variant = [&](const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = good;
    edit(j);
    return write_model_text(dir / name, j.dump());
  };

  CHECK_THROWS_WITH_AS(mien::load_model(dir / "missing.json"), doctest::Contains("missing.json"), FileError);
  const std::string truncated = write_model_text(dir / "truncated.json", good.dump().substr(0, 200));
  CHECK_THROWS_WITH_AS(mien::load_model(truncated), doctest::Contains("truncated.json: not valid JSON"), FileError);
  CHECK_THROWS_WITH_AS(mien::load_model(variant("v2.json", [](auto& j) { j["version"] = 2; })),
                       doctest::Contains("version 2 is not supported"), FileError);
  CHECK_THROWS_WITH_AS(mien::load_model(variant("fmt.json", [](auto& j) { j["format"] = "mien-trainingset"; })),
                       doctest::Contains("not a mien model"), FileError);
  CHECK_THROWS_WITH_AS(mien::load_model(variant("order.json", [](auto& j) { std::swap(j["emotions"][0], j["emotions"][1]); })),
                       doctest::Contains("emotion order is binding"), FileError);
  CHECK_THROWS_WITH_AS(mien::load_model(variant("rows.json", [](auto& j) { j["weights"].erase(0); })),
                       doctest::Contains("weights: has 6 rows but \"centres\" 7"), FileError);
  CHECK_THROWS_WITH_AS(mien::load_model(variant("cols.json", [](auto& j) { j["weights"][2].erase(0); })),
                       doctest::Contains("weights[2]: expected a list of 60, got 59 entries"), FileError);
  CHECK_THROWS_WITH_AS(mien::load_model(variant("centre.json", [](auto& j) { j["centres"][1].push_back(0.0); })),
                       doctest::Contains("centres[1]: expected a list of 6"), FileError);
  CHECK_THROWS_WITH_AS(mien::load_model(variant("nan.json", [](auto& j) { j["weights"][0][4] = nullptr; })),
                       doctest::Contains("weights[0][4]: expected a number, got null"), FileError);
  CHECK_THROWS_WITH_AS(mien::load_model(variant("sd.json", [](auto& j) { j["standard_values"][9] = 0.0; })),
                       doctest::Contains("standard_values[9]: is 0, outside"), FileError);
  CHECK_THROWS_WITH_AS(mien::load_model(variant("sigma.json", [](auto& j) { j["sigma"] = -1.0; })),
                       doctest::Contains("sigma: is -1, outside"), FileError);
  CHECK_THROWS_WITH_AS(mien::load_model(variant("kind.json", [](auto& j) { j["kind"] = "rbn7"; })),
                       doctest::Contains("unknown model kind"), FileError);
  CHECK_THROWS_WITH_AS(mien::load_model(variant("type.json", [](auto& j) { j["sigma"] = "wide"; })),
                       doctest::Contains("sigma"), FileError);
  // A literal NaN is not JSON at all.
  std::string nan_text = good.dump();
  nan_text.replace(nan_text.find("\"sigma\":") + 8, 3, "NaN");
  CHECK_THROWS_WITH_AS(mien::load_model(write_model_text(dir / "nan_literal.json", nan_text)),
                       doctest::Contains("not valid JSON"), FileError);
}

TEST_CASE("model: save is atomic: a failed save leaves the previous file") {
  const auto dir = mien::test::temp_dir("model-atomic");
  const auto r = train(full_samples(), "rbn2");
  const auto path = dir / "m.json";
  mien::save_model(path, *r.model);
  const std::string before = mien::read_file(path);
  CHECK_THROWS_AS(mien::save_model(dir / "no-such-dir" / "m.json", *r.model), mien::FileError);
  CHECK(mien::read_file(path) == before);
}

namespace {

double y_of(const std::vector<double>& d, int point) { return d[2 * static_cast<std::size_t>(point) + 1]; }

}  // namespace

TEST_CASE("default training set: 30 samples, happy measured, five emotions authored, AU directions") {
  const auto set = mien::read_training_set(mien::test::assets() / "training" / "default.json");
  REQUIRE(set.samples.size() == 30);
  CHECK(set.provenance.find("10.6084/m9.figshare.5047666.v5") != std::string::npos);
  CHECK(set.provenance.find("CC BY 4.0") != std::string::npos);
  int measured = 0;
  for (std::size_t i = 0; i < 30; ++i) {
    const auto& s = set.samples[i];
    const std::size_t emotion = i / 5;
    CAPTURE(i);
    CHECK(s.emotion == single(emotion, 1.0 - 0.1 * static_cast<double>(i % 5)));
    CHECK(s.origin == (emotion == 0 ? "measured" : "authored"));
    measured += s.origin == "measured";
    CHECK(!s.note.empty());
    // The face-frame points (inner eye corners 12, 14) never move in normalized units.
    for (int p : {12, 14}) {
      CHECK(std::abs(s.displacement[2 * p]) < 1e-12);
      CHECK(std::abs(y_of(s.displacement, p)) < 1e-12);
    }
  }
  CHECK(measured == 5);
  // Degrees are ordered by strength: each degree moves the mouth corners less than the
  // one above it (happy measured by quantile, the others by the measured curve).
  for (std::size_t e = 0; e < 6; ++e)
    for (std::size_t k = 0; k + 1 < 5; ++k) {
      const auto& a = set.samples[5 * e + k].displacement;
      const auto& b = set.samples[5 * e + k + 1].displacement;
      double na = 0.0, nb = 0.0;
      for (std::size_t c = 0; c < a.size(); ++c) na += a[c] * a[c], nb += b[c] * b[c];
      CHECK(na > nb);
    }
  // y is up along the face. happy: corners (18, 22) up; sad: corners down, inner brows
  // (4, 5) up; surprised: all brows up, lower lip (24) down; angry: inner brows down
  // and inward (x of 4 grows, x of 5 shrinks); fear: brows up, lower lip down;
  // disgusted: upper lip (20) up.
  const auto& happy = set.samples[0].displacement;
  const auto& sad = set.samples[5].displacement;
  const auto& angry = set.samples[10].displacement;
  const auto& fear = set.samples[15].displacement;
  const auto& surprised = set.samples[20].displacement;
  const auto& disgusted = set.samples[25].displacement;
  CHECK(y_of(happy, 18) > 0.05);
  CHECK(y_of(happy, 22) > 0.05);
  CHECK(y_of(sad, 18) < 0.0);
  CHECK(y_of(sad, 4) > 0.0);
  for (int p = 0; p < 10; ++p) CHECK(y_of(surprised, p) > 0.0);
  CHECK(y_of(surprised, 24) < -0.3);
  CHECK(y_of(angry, 4) < 0.0);
  CHECK(angry[2 * 4] > 0.0);
  CHECK(angry[2 * 5] < 0.0);
  CHECK(y_of(fear, 2) > 0.0);
  CHECK(y_of(fear, 24) < 0.0);
  CHECK(y_of(disgusted, 20) > 0.0);
}

TEST_CASE("default training set: the happy samples are the London smiles' strength quintiles") {
  auto data = MIEN_REQUIRE_SHARED_DATA();
  if (!data) return;
  const auto& schema = mien::Schema::fcp30();
  const auto faces = mien::FaceSet::load(*data / "london", schema);
  std::vector<std::vector<double>> smiles;
  for (const auto& p : faces.pairs("dlib")) smiles.push_back(mien::normalized_displacement(p.neutral->points, p.expressive->points, schema));
  REQUIRE(smiles.size() == 69);
  const auto degrees = mien::measured_happy_degrees(smiles, "London dlib smiles", schema);
  const auto set = mien::read_training_set(mien::test::assets() / "training" / "default.json");
  for (std::size_t k = 0; k < 5; ++k) CHECK(distance(set.samples[k].displacement, degrees[k].displacement) < 1e-12);
}

TEST_CASE("bundled models: trained from the default set with the paper's sigmas, reproduce it") {
  const auto set = mien::read_training_set(mien::test::assets() / "training" / "default.json");
  const auto samples = set.training_samples();
  for (const char* kind : {"rbn1", "rbn2"}) {
    CAPTURE(kind);
    const auto model = mien::load_model(mien::test::assets() / "models" / (std::string(kind) + ".json"));
    const auto& rbf = dynamic_cast<const mien::RbfModel&>(*model);
    CHECK(rbf.sigma() == *mien::paper_sigma(kind));
    CHECK(rbf.training_info()["source"] == "assets/training/default.json");
    for (const auto& s : samples) {
      if (std::string(kind) == "rbn2" && std::find(s.emotion.begin(), s.emotion.end(), 1.0) == s.emotion.end()) continue;
      CHECK(distance(model->displacement_vector(s.emotion), s.displacement) < 1e-9);
    }
    for (double v : model->displacement_vector(EmotionVector{})) CHECK(v == 0.0);
  }
}
