// The "additive" model: per-emotion monotone degree curves plus a mixture correction
// that vanishes on the axes (model_additive.h, docs/evaluation.md).

#include "mien/model_additive.h"

#include <algorithm>
#include <atomic>
#include <limits>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

#include "mien/emotion.h"
#include "mien/error.h"
#include "mien/json_reader.h"
#include "spd_solve.h"
#include "training_monitor.h"

namespace mien {

std::vector<double> pchip_slopes(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  std::vector<double> d(n, 0.0);
  if (n < 2) return d;
  std::vector<double> h(n - 1), delta(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    h[k] = x[k + 1] - x[k];
    delta[k] = (y[k + 1] - y[k]) / h[k];
  }
  if (n == 2) return {delta[0], delta[0]};
  auto sign = [](double v) { return (v > 0) - (v < 0); };
  // Interior: zero at a local extremum of the data (keeps the curve monotone between
  // knots), otherwise the weighted harmonic mean of the neighbouring secants.
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (sign(delta[k - 1]) * sign(delta[k]) <= 0) continue;
    const double w1 = 2 * h[k] + h[k - 1], w2 = h[k] + 2 * h[k - 1];
    d[k] = (w1 + w2) / (w1 / delta[k - 1] + w2 / delta[k]);
  }
  // Ends: the one-sided three-point formula, limited so that it cannot overshoot.
  auto end_slope = [&](double h0, double h1, double m0, double m1) {
    double s = ((2 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
    if (sign(s) != sign(m0)) s = 0.0;
    else if (sign(m0) != sign(m1) && std::abs(s) > 3 * std::abs(m0)) s = 3 * m0;
    return s;
  };
  d[0] = end_slope(h[0], h[1], delta[0], delta[1]);
  d[n - 1] = end_slope(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
  return d;
}

double mixing_gate(const EmotionVector& x) {
  double g = 0.0;
  for (std::size_t a = 0; a < kEmotionCount; ++a)
    for (std::size_t b = a + 1; b < kEmotionCount; ++b) g += (x[a] * x[b]) * (x[a] * x[b]);
  return g;
}

namespace {

int active_count(const EmotionVector& e) {
  return static_cast<int>(std::count_if(e.begin(), e.end(), [](double v) { return v != 0.0; }));
}

/// f(t) for one output coordinate c of a curve (cubic Hermite inside, linear outside).
double curve_at(const DegreeCurve& cv, std::size_t c, double t) {
  const auto& x = cv.degrees;
  const std::size_t n = x.size();
  if (n < 2) return 0.0;
  if (t <= x[0]) return cv.values[0][c] + cv.slopes[0][c] * (t - x[0]);
  if (t >= x[n - 1]) return cv.values[n - 1][c] + cv.slopes[n - 1][c] * (t - x[n - 1]);
  std::size_t k = 0;
  while (t > x[k + 1]) ++k;
  const double h = x[k + 1] - x[k];
  const double s = (t - x[k]) / h;
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * cv.values[k][c] + (s3 - 2 * s2 + s) * h * cv.slopes[k][c] +
         (-2 * s3 + 3 * s2) * cv.values[k + 1][c] + (s3 - s2) * h * cv.slopes[k + 1][c];
}

double kernel(const EmotionVector& x, const Eigen::MatrixXd& centres, Eigen::Index j, double inv_two_sigma_sq) {
  double r2 = 0.0;
  for (std::size_t a = 0; a < kEmotionCount; ++a) {
    const double v = x[a] - centres(j, static_cast<Eigen::Index>(a));
    r2 += v * v;
  }
  return std::exp(-r2 * inv_two_sigma_sq);
}

EmotionVector row_emotion(const Eigen::MatrixXd& m, Eigen::Index i) {
  EmotionVector e{};
  for (std::size_t a = 0; a < kEmotionCount; ++a) e[a] = m(i, static_cast<Eigen::Index>(a));
  return e;
}

}  // namespace

void AdditiveModel::finish_curves() {
  for (auto& cv : curves_) {
    cv.slopes.assign(cv.degrees.size(), std::vector<double>(output_size_, 0.0));
    std::vector<double> y(cv.degrees.size());
    for (std::size_t c = 0; c < output_size_; ++c) {
      for (std::size_t k = 0; k < y.size(); ++k) y[k] = cv.values[k][c];
      const auto d = pchip_slopes(cv.degrees, y);
      for (std::size_t k = 0; k < y.size(); ++k) cv.slopes[k][c] = d[k];
    }
  }
}

void AdditiveModel::displacement(const EmotionVector& emotion, double* out) const {
  std::fill(out, out + output_size_, 0.0);
  for (std::size_t e = 0; e < kEmotionCount; ++e) {
    if (emotion[e] == 0.0) continue;  // exactly nothing from a slider at zero
    for (std::size_t c = 0; c < output_size_; ++c) out[c] += curve_at(curves_[e], c, emotion[e]);
  }
  if (mix_centres_.rows() == 0) return;
  const double gate = mixing_gate(emotion);
  if (gate == 0.0) return;  // on an axis: the single-emotion result, exactly
  const double inv = 1.0 / (2.0 * sigma_ * sigma_);
  for (Eigen::Index j = 0; j < mix_centres_.rows(); ++j) {
    const double k = gate * kernel(emotion, mix_centres_, j, inv);
    for (std::size_t c = 0; c < output_size_; ++c) out[c] += k * mix_weights_(j, static_cast<Eigen::Index>(c));
  }
}

std::vector<double> AdditiveModel::curve_value(std::size_t emotion, double t) const {
  std::vector<double> v(output_size_, 0.0);
  if (t == 0.0) return v;
  for (std::size_t c = 0; c < output_size_; ++c) v[c] = curve_at(curves_.at(emotion), c, t);
  return v;
}

std::vector<std::pair<std::string, double>> AdditiveModel::contributions(const EmotionVector& emotion) const {
  std::vector<std::pair<std::string, double>> parts;
  auto norm = [](const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x * x;
    return std::sqrt(s);
  };
  std::vector<double> total(output_size_);
  displacement(emotion, total.data());
  std::vector<double> axes(output_size_, 0.0);
  for (std::size_t e = 0; e < kEmotionCount; ++e) {
    if (emotion[e] == 0.0) continue;
    const auto v = curve_value(e, emotion[e]);
    for (std::size_t c = 0; c < output_size_; ++c) axes[c] += v[c];
    parts.emplace_back(std::string(kEmotionNames[e]) + " degree curve", norm(v));
  }
  for (std::size_t c = 0; c < output_size_; ++c) axes[c] = total[c] - axes[c];
  if (mix_centres_.rows() > 0) parts.emplace_back("mixture correction", norm(axes));
  double sum = 0.0;
  for (const auto& p : parts) sum += p.second;
  if (sum == 0.0) return {};
  for (auto& p : parts) p.second /= sum;
  return parts;
}

TrainResult AdditiveModel::train(const std::vector<TrainingSample>& samples, std::optional<double> sigma,
                                 const std::string& provenance, const RbfSolveOptions& run) {
  const auto start = std::chrono::steady_clock::now();
  detail::TrainingMonitor monitor(run.progress);
  const int threads = detail::resolve_threads(run.threads);
  monitor.stage("preparing samples", 0.0, 0.02, samples.size());
  if (samples.empty()) throw DataError("additive model: no training samples");
  auto model = std::make_unique<AdditiveModel>();
  model->output_size_ = samples.front().displacement.size();
  if (model->output_size_ == 0) throw DataError("additive model: " + samples.front().source + " has no displacement");

  std::map<EmotionVector, std::string> seen;
  std::vector<const TrainingSample*> mixed;
  std::array<std::vector<const TrainingSample*>, kEmotionCount> single;
  std::vector<std::string> notes;
  for (const auto& s : samples) {
    if (s.displacement.size() != model->output_size_)
      throw DataError("additive model: " + s.source + " has " + std::to_string(s.displacement.size()) +
                      " displacement values, expected " + std::to_string(model->output_size_));
    for (double v : s.displacement)
      if (!std::isfinite(v)) throw DataError("additive model: " + s.source + " has a non-finite displacement");
    if (!in_range(s.emotion, kLabelRange)) {
      char range[64];
      std::snprintf(range, sizeof range, "[%g, %g]", kLabelRange.min, kLabelRange.max);
      throw DataError("additive model: " + s.source + " has emotion " + format_emotion(s.emotion) +
                      " (training labels must be finite and in " + range + ", mien/emotion.h)");
    }
    if (auto [it, fresh] = seen.emplace(s.emotion, s.source); !fresh)
      throw DataError("additive model: " + s.source + " and " + it->second + " share the input " +
                      format_emotion(s.emotion) + " (average them: --average-duplicates)");
    const int active = active_count(s.emotion);
    if (active == 0) {
      double m = 0.0;
      for (double v : s.displacement) m = std::max(m, std::abs(v));
      if (m > 1e-12)
        throw DataError("additive model: " + s.source +
                        " gives the all-zero input a non-zero displacement (the neutral face must not move)");
      continue;  // the neutral knot is every curve's first knot anyway
    }
    if (active == 1) {
      for (std::size_t e = 0; e < kEmotionCount; ++e)
        if (s.emotion[e] != 0.0) single[e].push_back(&s);
    } else {
      mixed.push_back(&s);
    }
  }

  for (std::size_t e = 0; e < kEmotionCount; ++e) {
    auto& list = single[e];
    std::sort(list.begin(), list.end(), [e](auto* a, auto* b) { return a->emotion[e] < b->emotion[e]; });
    DegreeCurve& cv = model->curves_[e];
    if (list.empty()) {
      notes.push_back(std::string(kEmotionNames[e]) + ": no samples, the slider has no effect");
      continue;
    }
    cv.degrees.push_back(0.0);
    cv.values.emplace_back(model->output_size_, 0.0);
    cv.sources.emplace_back();
    for (const auto* s : list) {
      cv.degrees.push_back(s->emotion[e]);
      cv.values.push_back(s->displacement);
      cv.sources.push_back(s->source);
    }
    notes.push_back(std::string(kEmotionNames[e]) + ": degree curve through " + std::to_string(list.size()) +
                    " sample(s)");
  }
  model->finish_curves();

  TrainReport report;
  const auto k = static_cast<Eigen::Index>(mixed.size());
  model->mix_centres_.resize(k, static_cast<Eigen::Index>(kEmotionCount));
  model->mix_weights_.resize(k, static_cast<Eigen::Index>(model->output_size_));
  for (Eigen::Index i = 0; i < k; ++i) {
    for (std::size_t a = 0; a < kEmotionCount; ++a)
      model->mix_centres_(i, static_cast<Eigen::Index>(a)) = mixed[static_cast<std::size_t>(i)]->emotion[a];
    model->mix_sources_.push_back(mixed[static_cast<std::size_t>(i)]->source);
  }
  const auto [dmin, dmax] = input_distance_range(model->mix_centres_);
  report.min_input_distance = dmin;
  report.max_input_distance = dmax;
  // Default width: the largest distance between mixed inputs (a smooth correction that
  // spreads over the mixture region), at least 0.5, one slider step's scale.
  model->sigma_ = sigma.value_or(std::max(0.5, dmax));
  if (!(model->sigma_ > 0.0) || !std::isfinite(model->sigma_))
    throw DataError("additive model: sigma must be a positive number, got " + std::to_string(model->sigma_));
  report.sigma = model->sigma_;
  if (k > 0) {
    const double inv = 1.0 / (2.0 * model->sigma_ * model->sigma_);
    Eigen::MatrixXd K(k, k);
    Eigen::MatrixXd R(k, static_cast<Eigen::Index>(model->output_size_));
    monitor.stage("kernel matrix", 0.02, 0.1, static_cast<std::size_t>(k));
    detail::parallel_for(k, threads, [&](Eigen::Index r0, Eigen::Index r1) {
      std::vector<double> axes(model->output_size_);
      for (Eigen::Index i = r0; i < r1; ++i) {
        const EmotionVector xi = row_emotion(model->mix_centres_, i);
        for (Eigen::Index j = 0; j <= i; ++j) K(i, j) = kernel(xi, model->mix_centres_, j, inv);  // lower triangle
        // Residual of the additive part, divided by the gate: K w = r / g.
        std::fill(axes.begin(), axes.end(), 0.0);
        for (std::size_t e = 0; e < kEmotionCount; ++e)
          if (xi[e] != 0.0)
            for (std::size_t c = 0; c < model->output_size_; ++c) axes[c] += curve_at(model->curves_[e], c, xi[e]);
        const double g = mixing_gate(xi);
        const auto& f = mixed[static_cast<std::size_t>(i)]->displacement;
        for (std::size_t c = 0; c < model->output_size_; ++c)
          R(i, static_cast<Eigen::Index>(c)) = (f[c] - axes[c]) / g;
      }
    });
    // The exact 2-norm condition (an SVD) while it is affordable, else the 1-norm
    // estimate from the factor (rbf.h, kExactConditionMaxSamples).
    const bool exact = k <= kExactConditionMaxSamples;
    double norm1 = 0.0;
    {
      Eigen::VectorXd columns = Eigen::VectorXd::Zero(k);
      for (Eigen::Index j = 0; j < k; ++j) {
        columns(j) += std::abs(K(j, j));
        for (Eigen::Index i = j + 1; i < k; ++i) {
          columns(j) += std::abs(K(i, j));
          columns(i) += std::abs(K(i, j));
        }
      }
      norm1 = columns.maxCoeff();
    }
    if (exact) report.condition_number = condition_number_2norm(Eigen::MatrixXd(K.selfadjointView<Eigen::Lower>()));
    monitor.stage("factorization", 0.1, 0.9);
    const bool positive = detail::cholesky_in_place(K, threads, [&](double f) { monitor.report(f); });
    monitor.stage("solve", 0.9, 0.95);
    double estimate = std::numeric_limits<double>::infinity();
    if (positive) {
      auto solve = [&](Eigen::VectorXd& v) {
        K.triangularView<Eigen::Lower>().solveInPlace(v);
        K.triangularView<Eigen::Lower>().adjoint().solveInPlace(v);
      };
      estimate = norm1 * detail::estimate_inverse_norm1(k, solve, solve);
    }
    report.condition_estimate = estimate;
    report.condition_exact = exact;
    if (!exact) report.condition_number = estimate;
    if (!positive || !(report.condition_number < kMaxRbfConditionNumber))
      throw DataError("additive model: the mixture correction system is numerically singular (condition " +
                      std::to_string(positive ? report.condition_number : std::numeric_limits<double>::infinity()) +
                      ", sigma " + std::to_string(model->sigma_) +
                      "): use a smaller sigma or fewer, more distinct mixed samples");
    detail::cholesky_solve_in_place(K, R, threads);
    model->mix_weights_ = std::move(R);
    notes.push_back("mixture correction: " + std::to_string(k) + " mixed sample(s), sigma " +
                    std::to_string(model->sigma_));
  } else {
    notes.push_back("mixture correction: none (no mixed samples); mixtures are the sum of the degree curves");
  }

  monitor.stage("training error", 0.95, 1.0);
  std::vector<double> worst_of(static_cast<std::size_t>(threads), 0.0);
  std::atomic<int> slot{0};
  detail::parallel_for(static_cast<Eigen::Index>(samples.size()), threads, [&](Eigen::Index r0, Eigen::Index r1) {
    const int mine = slot++;
    std::vector<double> out(model->output_size_);
    double w = 0.0;
    for (Eigen::Index i = r0; i < r1; ++i) {
      const TrainingSample& s = samples[static_cast<std::size_t>(i)];
      model->displacement(s.emotion, out.data());
      for (std::size_t c = 0; c < out.size(); ++c) w = std::max(w, std::abs(out[c] - s.displacement[c]));
    }
    worst_of[static_cast<std::size_t>(mine)] = w;
  });
  report.max_training_error = *std::max_element(worst_of.begin(), worst_of.end());
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  model->training_ = {{"source", provenance}, {"samples", samples.size()}, {"mixed_samples", k}};

  TrainResult result;
  result.samples = samples.size();
  result.report = report;
  result.notes = std::move(notes);
  result.model = std::move(model);
  monitor.done();
  return result;
}

nlohmann::json AdditiveModel::to_json() const {
  nlohmann::json curves = nlohmann::json::array();
  for (std::size_t e = 0; e < kEmotionCount; ++e) {
    const auto& cv = curves_[e];
    nlohmann::json knots = nlohmann::json::array();
    for (std::size_t k = 1; k < cv.degrees.size(); ++k)  // the neutral knot is implied
      knots.push_back({{"degree", cv.degrees[k]}, {"displacement", cv.values[k]}, {"source", cv.sources[k]}});
    curves.push_back({{"emotion", std::string(kEmotionNames[e])}, {"knots", knots}});
  }
  nlohmann::json mix = nlohmann::json::array();
  for (Eigen::Index j = 0; j < mix_centres_.rows(); ++j) {
    std::vector<double> c(kEmotionCount), w(output_size_);
    for (std::size_t a = 0; a < kEmotionCount; ++a) c[a] = mix_centres_(j, static_cast<Eigen::Index>(a));
    for (std::size_t o = 0; o < output_size_; ++o) w[o] = mix_weights_(j, static_cast<Eigen::Index>(o));
    mix.push_back({{"centre", c}, {"weight", w}, {"source", mix_sources_[static_cast<std::size_t>(j)]}});
  }
  std::vector<std::string> emotions(kEmotionNames.begin(), kEmotionNames.end());
  return {{"format", "mien-model"}, {"version", 1},       {"kind", kKind},
          {"emotions", emotions},   {"schema", "fcp30"},  {"output_size", output_size_},
          {"curves", curves},       {"correction", {{"sigma", sigma_}, {"gate", "sum_{a<b} x_a^2 x_b^2"}, {"centres", mix}}},
          {"training", training_}};
}

std::unique_ptr<AdditiveModel> AdditiveModel::from_json(const nlohmann::json& j, const std::string& file) {
  // Bounds on what a file may hold: knots are slider values (0, 2]; displacements are
  // base units, which training refuses past 2 (1e3 is "no face", not a tight bound);
  // the correction's weights solve a system whose condition training keeps below 1e13.
  constexpr double kMaxDisplacement = 1e3;
  constexpr double kMaxWeight = 1e9;
  constexpr double kMaxSigma = 1e3;
  constexpr std::size_t kMaxCorrections = 1000000;
  const double max_slider = std::max(-kEmotionRange.min, kEmotionRange.max);
  JsonValue top(j, file);
  top.expect_object();
  top["kind"].expect_string(kKind);
  auto m = std::make_unique<AdditiveModel>();
  m->output_size_ = static_cast<std::size_t>(top["output_size"].integer(2, 2 * 1000));
  JsonValue curves = top["curves"];
  curves.expect_array(kEmotionCount);
  for (std::size_t e = 0; e < kEmotionCount; ++e) {
    const JsonValue curve = curves.at(e);
    curve["emotion"].expect_string(kEmotionNames[e]);
    DegreeCurve& cv = m->curves_[e];
    JsonValue knots = curve["knots"];
    knots.expect_array();
    if (knots.size() == 0) continue;
    cv.degrees.push_back(0.0);
    cv.values.emplace_back(m->output_size_, 0.0);
    cv.sources.emplace_back();
    for (std::size_t k = 0; k < knots.size(); ++k) {
      const JsonValue knot = knots.at(k);
      const double t = knot["degree"].number(0.0, kEmotionRange.max);
      if (!(t > cv.degrees.back())) knot["degree"].fail("knots must ascend from 0");
      cv.degrees.push_back(t);
      cv.values.push_back(knot["displacement"].numbers(m->output_size_, -kMaxDisplacement, kMaxDisplacement));
      const auto source = knot.optional("source");
      cv.sources.push_back(source ? source->string() : std::string());
    }
  }
  m->finish_curves();
  const JsonValue corr = top["correction"];
  JsonValue mix = corr["centres"];
  mix.expect_array();
  if (mix.size() > kMaxCorrections) mix.fail("has more than " + std::to_string(kMaxCorrections) + " entries");
  const auto k = static_cast<Eigen::Index>(mix.size());
  m->sigma_ = k > 0 ? corr["sigma"].number(1e-6, kMaxSigma) : corr["sigma"].number(0.0, kMaxSigma);
  m->mix_centres_.resize(k, static_cast<Eigen::Index>(kEmotionCount));
  m->mix_weights_.resize(k, static_cast<Eigen::Index>(m->output_size_));
  for (Eigen::Index i = 0; i < k; ++i) {
    const JsonValue entry = mix.at(static_cast<std::size_t>(i));
    const auto c = entry["centre"].numbers(kEmotionCount, -max_slider, max_slider);
    const auto w = entry["weight"].numbers(m->output_size_, -kMaxWeight, kMaxWeight);
    for (std::size_t a = 0; a < kEmotionCount; ++a) m->mix_centres_(i, static_cast<Eigen::Index>(a)) = c[a];
    for (std::size_t o = 0; o < m->output_size_; ++o) m->mix_weights_(i, static_cast<Eigen::Index>(o)) = w[o];
    const auto source = entry.optional("source");
    m->mix_sources_.push_back(source ? source->string() : std::string());
  }
  if (const auto training = top.optional("training")) {
    if (!training->is_object()) training->fail("expected an object, got " + training->type_name());
    m->training_ = training->raw();
  } else {
    m->training_ = nlohmann::json::object();
  }
  return m;
}

}  // namespace mien
