// The "additive" model: one model for degrees and mixtures (model_additive.h).

#include <cmath>
#include <vector>

#include <algorithm>

#include "mien/error.h"
#include "mien/training_set.h"
#include "mien/model.h"
#include "mien/model_additive.h"
#include "test_common.h"

namespace {

using mien::AdditiveModel;
using mien::EmotionVector;
using mien::TrainingSample;

constexpr std::size_t kOut = 60;
// Normalized y is up along the face: + = up.
constexpr std::size_t kMouthCornerLy = 2 * 18 + 1, kMouthCornerRy = 2 * 22 + 1;
constexpr std::size_t kInnerBrowLy = 2 * 4 + 1, kInnerBrowRy = 2 * 5 + 1;

EmotionVector emo(double happy, double sad = 0, double angry = 0, double fear = 0, double surprised = 0,
                  double disgusted = 0) {
  return {happy, sad, angry, fear, surprised, disgusted};
}

// Happy lifts the mouth corners nonlinearly in the degree (t^2), widens the mouth
// linearly; sad lowers the corners and lifts the inner brows; surprised lifts all brows.
std::vector<double> happy_shape(double t) {
  std::vector<double> d(kOut, 0.0);
  d[kMouthCornerLy] = d[kMouthCornerRy] = 0.2 * t * t;
  d[2 * 18] = -0.05 * t;
  d[2 * 22] = 0.05 * t;
  return d;
}
std::vector<double> sad_shape() {
  std::vector<double> d(kOut, 0.0);
  d[kMouthCornerLy] = d[kMouthCornerRy] = -0.08;
  d[kInnerBrowLy] = d[kInnerBrowRy] = 0.06;
  return d;
}
std::vector<double> surprised_shape() {
  std::vector<double> d(kOut, 0.0);
  for (std::size_t p = 0; p < 10; ++p) d[2 * p + 1] = 0.15;
  d[2 * 24 + 1] = -0.3;  // jaw drops
  return d;
}

TrainingSample make_sample(EmotionVector e, std::vector<double> d, std::string src) {
  TrainingSample s;
  s.emotion = e;
  s.displacement = std::move(d);
  s.source = std::move(src);
  return s;
}

std::vector<TrainingSample> happy_degree_samples() {
  std::vector<TrainingSample> s;
  for (double t : {1.0, 0.9, 0.8, 0.7, 0.6}) s.push_back(make_sample(emo(t), happy_shape(t), "happy " + std::to_string(t)));
  s.push_back(make_sample(emo(0, 1), sad_shape(), "sad"));
  s.push_back(make_sample(emo(0, 0, 0, 0, 1), surprised_shape(), "surprised"));
  return s;
}

// A mixed sample whose displacement is NOT the sum of its parts (the corners cancel
// less than additively), so the correction has work to do.
std::vector<TrainingSample> with_mixture() {
  auto s = happy_degree_samples();
  auto d = happy_shape(1.0);
  const auto sad = sad_shape();
  for (std::size_t c = 0; c < kOut; ++c) d[c] += sad[c];
  d[kMouthCornerLy] += 0.03;
  d[kMouthCornerRy] += 0.03;
  s.push_back(make_sample(emo(1, 1), d, "happy+sad"));
  return s;
}

std::vector<double> eval(const mien::ExpressionModel& m, EmotionVector e) {
  std::vector<double> out(m.output_size());
  m.displacement(e, out.data());
  return out;
}

}  // namespace

TEST_CASE("pchip_slopes: known values (secant, flat extremum, harmonic mean)") {
  CHECK(mien::pchip_slopes({0, 1}, {0, 2}) == std::vector<double>{2, 2});
  const auto lin = mien::pchip_slopes({0, 1, 2}, {0, 1, 2});
  CHECK(lin[0] == doctest::Approx(1).epsilon(1e-15));
  CHECK(lin[1] == doctest::Approx(1).epsilon(1e-15));
  CHECK(lin[2] == doctest::Approx(1).epsilon(1e-15));
  CHECK(mien::pchip_slopes({0, 1, 2}, {0, 1, 1})[1] == 0.0);  // flat at a plateau: no overshoot
  // x = 0,1,3; y = 0,1,4: secants 1 and 1.5, weights 5 and 4 -> 9 / (5 + 4/1.5) = 27/23.
  CHECK(mien::pchip_slopes({0, 1, 3}, {0, 1, 4})[1] == doctest::Approx(27.0 / 23.0).epsilon(1e-15));
}

TEST_CASE("additive: reproduces every training sample (degrees exactly, mixtures to 1e-12)") {
  const auto samples = with_mixture();
  auto r = AdditiveModel::train(samples, std::nullopt, "test");
  for (const auto& s : samples) {
    const auto out = eval(*r.model, s.emotion);
    const bool single = std::count_if(s.emotion.begin(), s.emotion.end(), [](double v) { return v != 0; }) == 1;
    for (std::size_t c = 0; c < kOut; ++c) {
      if (single) CHECK(out[c] == s.displacement[c]);
      else CHECK(std::abs(out[c] - s.displacement[c]) < 1e-12);
    }
  }
  CHECK(r.report.max_training_error < 1e-12);
  CHECK(r.samples == samples.size());
}

TEST_CASE("additive: all sliders zero gives zero exactly") {
  auto r = AdditiveModel::train(with_mixture(), std::nullopt, "test");
  for (double v : eval(*r.model, emo(0))) CHECK(v == 0.0);
}

TEST_CASE("additive: other sliders zero give exactly the single-emotion curve, mixtures or not") {
  auto with = AdditiveModel::train(with_mixture(), std::nullopt, "test");
  auto without = AdditiveModel::train(happy_degree_samples(), std::nullopt, "test");
  const auto& m = static_cast<const AdditiveModel&>(*with.model);
  for (double t : {0.05, 0.3, 0.65, 0.73, 1.0, 1.3}) {
    const auto a = eval(*with.model, emo(t));
    const auto b = eval(*without.model, emo(t));
    const auto curve = m.curve_value(0, t);
    for (std::size_t c = 0; c < kOut; ++c) {
      CHECK(a[c] == curve[c]);
      CHECK(a[c] == b[c]);  // the correction cannot leak onto an axis
    }
    const auto sad = eval(*with.model, emo(0, t));
    const auto sad_alone = eval(*without.model, emo(0, t));
    for (std::size_t c = 0; c < kOut; ++c) CHECK(sad[c] == sad_alone[c]);
  }
}

TEST_CASE("additive: each slider is monotone (data monotone) and C1 through the knots") {
  auto r = AdditiveModel::train(happy_degree_samples(), std::nullopt, "test");
  double prev = -1.0;
  for (int i = 0; i <= 1500; ++i) {
    const double t = 0.001 * i;
    const double y = eval(*r.model, emo(t))[kMouthCornerLy];
    CHECK(y >= prev);  // never decreasing: happy only ever lifts the corners more
    prev = y;
  }
  // C1 at the knot 0.8: one-sided difference quotients agree to O(h).
  const double h = 1e-6;
  const double y0 = eval(*r.model, emo(0.8))[kMouthCornerLy];
  const double left = (y0 - eval(*r.model, emo(0.8 - h))[kMouthCornerLy]) / h;
  const double right = (eval(*r.model, emo(0.8 + h))[kMouthCornerLy] - y0) / h;
  CHECK(left == doctest::Approx(right).epsilon(1e-4));
  // Past the last knot the curve continues linearly with its end slope.
  const double a = eval(*r.model, emo(1.2))[kMouthCornerLy], b = eval(*r.model, emo(1.4))[kMouthCornerLy];
  const double one = eval(*r.model, emo(1.0))[kMouthCornerLy];
  CHECK(b - a == doctest::Approx(a - one).epsilon(1e-12));
  CHECK(a > one);
}

TEST_CASE("additive: a mixture shows both parts (happy+surprised: corners up AND brows up)") {
  // Without mixed samples a mixture is exactly the sum of its parts.
  auto r = AdditiveModel::train(happy_degree_samples(), std::nullopt, "test");
  const auto mix = eval(*r.model, emo(1, 0, 0, 0, 1));
  const auto h = eval(*r.model, emo(1));
  const auto s = eval(*r.model, emo(0, 0, 0, 0, 1));
  for (std::size_t c = 0; c < kOut; ++c) CHECK(mix[c] == h[c] + s[c]);
  CHECK(mix[kMouthCornerLy] == 0.2 * 1.0 * 1.0);  // happy's corners up
  CHECK(mix[kInnerBrowLy] == 0.15);               // surprised's brows up
  // Never the near-constant RBN1 output: the mixture follows its sliders.
  const auto half = eval(*r.model, emo(0.5, 0, 0, 0, 0.5));
  CHECK(half[kInnerBrowLy] == doctest::Approx(0.075).epsilon(1e-12));
  CHECK(mix[kMouthCornerLy] - half[kMouthCornerLy] > 0.1);

  // A happy+sad sample adds a correction that decays away from it: at happy+surprised,
  // sqrt(2) from the centre, it is 0.03 * exp(-2 / (2 * 0.5^2)) = 0.03 * e^-4.
  auto c = AdditiveModel::train(with_mixture(), std::nullopt, "test");
  const auto mixc = eval(*c.model, emo(1, 0, 0, 0, 1));
  CHECK(mixc[kMouthCornerLy] - mix[kMouthCornerLy] == doctest::Approx(0.03 * std::exp(-4.0)).epsilon(1e-9));
  CHECK(mixc[kInnerBrowLy] == mix[kInnerBrowLy]);  // the residual had no brow part
}

TEST_CASE("additive: path happy -> sad moves the corners down and the inner brows up monotonically") {
  auto r = AdditiveModel::train(happy_degree_samples(), std::nullopt, "test");
  double corner = 1e9, brow = -1e9;
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.01 * i;
    const auto d = eval(*r.model, emo(1 - t, t));
    CHECK(d[kMouthCornerLy] <= corner);
    CHECK(d[kInnerBrowLy] >= brow);
    corner = d[kMouthCornerLy];
    brow = d[kInnerBrowLy];
  }
  CHECK(corner == doctest::Approx(-0.08).epsilon(1e-12));
  CHECK(brow == doctest::Approx(0.06).epsilon(1e-12));
}

TEST_CASE("additive: JSON round trip gives bitwise the same outputs") {
  auto r = AdditiveModel::train(with_mixture(), std::nullopt, "test");
  const auto j = r.model->to_json();
  CHECK(j.at("kind") == "additive");
  auto back = AdditiveModel::from_json(nlohmann::json::parse(j.dump()));
  for (EmotionVector e : {emo(0.77), emo(1, 1), emo(0.3, 0.6, 0, 0, 0.2), emo(0, 0, 0, 0, 1.2)})
    CHECK(eval(*back, e) == eval(*r.model, e));
  CHECK(back->mixture_count() == 1);
}

TEST_CASE("additive: bad training data are DataErrors naming the samples") {
  auto s = happy_degree_samples();
  s.push_back(make_sample(emo(0.9), happy_shape(0.9), "again 0.9"));
  CHECK_THROWS_WITH_AS(AdditiveModel::train(s, std::nullopt, ""), doctest::Contains("again 0.9"), mien::DataError);
  auto neg = happy_degree_samples();
  neg.push_back(make_sample(emo(-0.5), happy_shape(0.5), "negative"));
  CHECK_THROWS_AS(AdditiveModel::train(neg, std::nullopt, ""), mien::DataError);
  auto moving_neutral = happy_degree_samples();
  moving_neutral.push_back(make_sample(emo(0), happy_shape(0.5), "neutral that moves"));
  CHECK_THROWS_AS(AdditiveModel::train(moving_neutral, std::nullopt, ""), mien::DataError);
  CHECK_THROWS_AS(AdditiveModel::train({}, std::nullopt, ""), mien::DataError);
  CHECK_THROWS_AS(AdditiveModel::train(with_mixture(), -1.0, ""), mien::DataError);
}

TEST_CASE("additive: trained through train_model, saved and loaded through the model files") {
  mien::TrainOptions o;
  o.kind = "additive";
  auto r = mien::train_model(with_mixture(), o, "test");
  REQUIRE(r.model->kind() == "additive");
  const auto dir = mien::test::temp_dir("additive");
  mien::save_model(dir / "additive.json", *r.model);
  auto back = mien::load_model(dir / "additive.json");
  CHECK(back->kind() == "additive");
  for (EmotionVector e : {emo(0.77), emo(1, 1), emo(0.3, 0.6, 0, 0, 0.2)}) CHECK(eval(*back, e) == eval(*r.model, e));
  const auto kinds = mien::model_kinds();
  CHECK(std::find(kinds.begin(), kinds.end(), "additive") != kinds.end());
}

TEST_CASE("additive: the bundled model reproduces the default training set") {
  const auto samples = mien::read_training_set(mien::test::assets() / "training/default.json").training_samples();
  auto m = mien::load_model(mien::test::assets() / "models/additive.json");
  REQUIRE(m->kind() == "additive");
  for (const auto& s : samples) {
    const auto out = eval(*m, s.emotion);
    for (std::size_t c = 0; c < out.size(); ++c) CHECK(out[c] == s.displacement[c]);
  }
}
