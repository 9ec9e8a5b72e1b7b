// RBN1 / RBN2: the paper's networks as ExpressionModels. See model_rbf.h.
#include "mien/model_rbf.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <ctime>
#include <map>
#include <sstream>

#include "mien/emotion.h"
#include "mien/error.h"
#include "mien/assert.h"
#include "mien/json_reader.h"
#include "spd_solve.h"
#include "training_monitor.h"

namespace mien {
namespace {

// Below this a coordinate "does not move" over the training set: divide by 1 instead.
constexpr double kMinStandardValue = 1e-12;
// A displacement smaller than this (base units) at the all-zero emotion is the neutral.
constexpr double kNeutralTolerance = 1e-12;
// What a model file may hold. Weights: the bundled rbn1 (sigma 0.5, an ill-conditioned
// system) reaches 6e7; 1e9 leaves room for that and refuses garbage such as 1e10 or
// 1e308, which would move a face by light years. Standard values: a spread of
// displacements that training refuses past 2 base. Sigma: widths between 1e-6 and 1e3
// slider units (the sliders span 3).
constexpr double kMaxModelWeight = 1e9;
constexpr double kMaxStandardValue = 10.0;
constexpr double kMinModelSigma = 1e-6;
constexpr double kMaxModelSigma = 1e3;
constexpr std::size_t kMaxModelCentres = 1000000;

bool is_zero(const EmotionVector& e) {
  return std::all_of(e.begin(), e.end(), [](double v) { return v == 0.0; });
}

/// True when exactly one slider is 1 and the others are 0 (the paper's RBN2 inputs).
bool is_full_single_emotion(const EmotionVector& e) {
  int ones = 0;
  for (double v : e) {
    if (v == 1.0) ++ones;
    else if (v != 0.0) return false;
  }
  return ones == 1;
}

std::string iso_date_now() {
  const std::time_t t = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buf;
}

void validate_samples(const std::vector<TrainingSample>& samples) {
  if (samples.empty()) throw DataError("model training: no training samples");
  const std::size_t n = samples.front().displacement.size();
  if (n == 0 || n % 2 != 0)
    throw DataError("model training: " + samples.front().source + " has " + std::to_string(n) +
                    " displacement values (need 2 per point)");
  for (const TrainingSample& s : samples) {
    if (s.displacement.size() != n)
      throw DataError("model training: " + s.source + " has " + std::to_string(s.displacement.size()) +
                      " displacement values, the first sample " + std::to_string(n));
    for (double v : s.emotion)
      if (!std::isfinite(v)) throw DataError("model training: " + s.source + " has a non-finite emotion value");
    for (double v : s.displacement)
      if (!std::isfinite(v)) throw DataError("model training: " + s.source + " has a non-finite displacement");
  }
}

/// Samples grouped by identical emotion vector, in first-seen order.
struct SampleGroup {
  EmotionVector emotion{};
  std::vector<const TrainingSample*> members;
};

std::vector<SampleGroup> group_by_emotion(const std::vector<const TrainingSample*>& used) {
  std::vector<SampleGroup> groups;
  std::map<EmotionVector, std::size_t> index;  // 10,000 samples: a search per sample would be O(m^2)
  for (const TrainingSample* s : used) {
    const auto [it, fresh] = index.emplace(s->emotion, groups.size());
    if (fresh) groups.push_back({s->emotion, {s}});
    else groups[it->second].members.push_back(s);
  }
  return groups;
}

/// A matrix stored as a list of rows of `cols` numbers, each within [-bound, bound].
Eigen::MatrixXd matrix_field(const JsonValue& rows, Eigen::Index cols, double bound) {
  JsonValue list = rows;
  list.expect_array();
  if (list.size() == 0) rows.fail("must be a non-empty list of rows");
  if (list.size() > kMaxModelCentres)
    rows.fail("has " + std::to_string(list.size()) + " rows; a model holds at most " + std::to_string(kMaxModelCentres));
  Eigen::MatrixXd m(static_cast<Eigen::Index>(list.size()), cols);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::vector<double> r = list.at(i).numbers(static_cast<std::size_t>(cols), -bound, bound);
    for (Eigen::Index k = 0; k < cols; ++k) m(static_cast<Eigen::Index>(i), k) = r[static_cast<std::size_t>(k)];
  }
  return m;
}

}  // namespace

TrainResult RbfModel::train(const std::vector<TrainingSample>& samples, const TrainOptions& options,
                            const std::string& provenance) {
  const std::string& kind = options.kind;
  MIEN_ASSERT(kind == model_kind::rbn1 || kind == model_kind::rbn2, "RbfModel::train: kind " + kind);
  detail::TrainingMonitor monitor(options.progress);
  const int threads = detail::resolve_threads(options.threads);
  monitor.stage("preparing samples", 0.0, 0.01, samples.size());
  validate_samples(samples);
  TrainResult result;

  std::vector<const TrainingSample*> used;
  std::size_t skipped = 0;
  for (const TrainingSample& s : samples) {
    if (is_zero(s.emotion)) {
      double largest = 0.0;
      for (double v : s.displacement) largest = std::max(largest, std::abs(v));
      if (largest > kNeutralTolerance) {
        std::ostringstream msg;
        msg << s.source << ": all sliders are zero but the face moves (largest displacement " << largest
            << " base); all-zero sliders mean the neutral face, whose displacement is zero";
        throw DataError(msg.str());
      }
      result.notes.push_back(s.source + ": a neutral sample; the model adds its own at the zero vector");
      continue;
    }
    if (kind == model_kind::rbn2 && !is_full_single_emotion(s.emotion)) {
      ++skipped;
      continue;
    }
    used.push_back(&s);
  }
  if (skipped > 0)
    result.notes.push_back("rbn2 uses only samples at full strength of one emotion: skipped " +
                           std::to_string(skipped) + " of " + std::to_string(samples.size()) + " samples");
  if (used.empty())
    throw DataError("model training (" + kind + "): no usable samples" +
                    (kind == model_kind::rbn2 ? std::string(" (rbn2 needs samples with one emotion at 1 and the others at 0)")
                                    : std::string(" (every sample is neutral)")));

  std::vector<SampleGroup> groups = group_by_emotion(used);
  for (const SampleGroup& g : groups) {
    if (g.members.size() < 2) continue;
    if (!options.average_duplicates)
      throw DataError("model training: " + g.members[0]->source + " and " + g.members[1]->source +
                      " have the same emotion vector (" + format_emotion(g.emotion) +
                      "): an interpolating network cannot give two outputs for one input (average them: "
                      "--average-duplicates)");
    result.notes.push_back("averaged " + std::to_string(g.members.size()) + " samples at " + format_emotion(g.emotion));
  }

  const Eigen::Index m = static_cast<Eigen::Index>(groups.size());
  const Eigen::Index n = static_cast<Eigen::Index>(used.front()->displacement.size());
  Eigen::MatrixXd inputs = Eigen::MatrixXd::Zero(m + 1, kEmotionCount);  // last row: the neutral
  Eigen::MatrixXd targets = Eigen::MatrixXd::Zero(m + 1, n);
  std::vector<std::string> labels;
  std::map<std::string, int> origins;
  for (Eigen::Index i = 0; i < m; ++i) {
    const SampleGroup& g = groups[static_cast<std::size_t>(i)];
    for (std::size_t e = 0; e < kEmotionCount; ++e) inputs(i, static_cast<Eigen::Index>(e)) = g.emotion[e];
    for (const TrainingSample* s : g.members) {
      for (Eigen::Index k = 0; k < n; ++k) targets(i, k) += s->displacement[static_cast<std::size_t>(k)];
      ++origins[s->origin];
    }
    targets.row(i) /= static_cast<double>(g.members.size());
    labels.push_back(format_emotion(g.emotion) + " [" +
                     (g.members.size() == 1 ? g.members[0]->source
                                            : "mean of " + std::to_string(g.members.size()) + " samples") +
                     "]");
  }
  labels.push_back("neutral (added: zero vector, zero displacement)");

  // Standard values over the m training displacements (the added neutral is not data).
  Eigen::VectorXd standard(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto column = targets.col(k).head(m).array();
    const double sd = std::sqrt((column - column.mean()).square().mean());
    standard(k) = sd > kMinStandardValue ? sd : 1.0;
  }
  const Eigen::MatrixXd standardized = targets * standard.cwiseInverse().asDiagonal();

  std::string sigma_choice;
  double sigma = 0.0;
  if (options.auto_sigma) {
    // Raw displacements: the LOO table is then in base units (standardization would only
    // rescale each column, which an interpolating network follows exactly).
    monitor.stage("sigma search", 0.01, 0.8, static_cast<std::size_t>(m + 1));
    RbfSolveOptions search_run;
    search_run.threads = threads;
    search_run.progress = monitor.nested();
    result.sigma_search = choose_sigma_loo(inputs, targets, options.sigma_grid, search_run);
    sigma = result.sigma_search->best_sigma;
    std::ostringstream s;
    s << "automatic (leave-one-out over " << result.sigma_search->table.size() << " sigmas from "
      << result.sigma_search->min_input_distance << " to " << result.sigma_search->max_input_distance
      << ", RMS error " << result.sigma_search->best_loo_rms << " base)";
    sigma_choice = s.str();
  } else if (options.sigma) {
    sigma = *options.sigma;
    sigma_choice = "given";
  } else {
    sigma = *paper_sigma(kind);
    sigma_choice = "the paper's for " + kind;
  }

  auto model = std::make_unique<RbfModel>();
  model->kind_ = kind;
  monitor.stage("training", options.auto_sigma ? 0.8 : 0.01, 0.97, static_cast<std::size_t>(m + 1));
  RbfSolveOptions run;
  run.threads = threads;
  run.progress = monitor.nested();
  model->network_ = RbfNetwork::train(inputs, standardized, sigma, &result.report, run);
  model->standard_values_ = standard;
  model->labels_ = std::move(labels);
  model->finish();

  // The training error as a user sees it: de-standardized, neutral shift included.
  monitor.stage("training error", 0.97, 1.0);
  std::vector<double> worst_of(static_cast<std::size_t>(threads), 0.0);
  std::atomic<int> slot{0};
  detail::parallel_for(m + 1, threads, [&](Eigen::Index r0, Eigen::Index r1) {
    const int mine = slot++;
    std::vector<double> out(static_cast<std::size_t>(n));
    double w = 0.0;
    for (Eigen::Index i = r0; i < r1; ++i) {
      EmotionVector e{};
      for (std::size_t k = 0; k < kEmotionCount; ++k) e[k] = inputs(i, static_cast<Eigen::Index>(k));
      model->displacement(e, out.data());
      for (Eigen::Index k = 0; k < n; ++k) w = std::max(w, std::abs(out[static_cast<std::size_t>(k)] - targets(i, k)));
    }
    worst_of[static_cast<std::size_t>(mine)] = w;
  });
  const double worst = *std::max_element(worst_of.begin(), worst_of.end());
  result.report.max_training_error = worst;

  nlohmann::json training;
  training["source"] = provenance;
  training["samples"] = used.size();             // trained on (the neutral not counted)
  training["source_samples"] = samples.size();   // offered by the training set
  training["centres"] = m + 1;
  training["origins"] = origins;
  training["trained"] = iso_date_now();
  training["sigma_choice"] = sigma_choice;
  training["condition_number"] = result.report.condition_number;
  training["min_input_distance"] = result.report.min_input_distance;
  training["max_input_distance"] = result.report.max_input_distance;
  training["max_training_error_base"] = worst;
  training["neutral"] = "a sample at the zero vector with zero displacement is added, and s(0) is subtracted, "
                        "so all-zero sliders give exactly zero displacement";
  if (!result.notes.empty()) training["notes"] = result.notes;
  model->training_ = std::move(training);

  result.samples = used.size();
  result.model = std::move(model);
  monitor.done();
  return result;
}

void RbfModel::finish() {
  neutral_offset_.resize(network_.output_size());
  const EmotionVector zero{};
  network_.evaluate_into(zero.data(), neutral_offset_.data());
}

void RbfModel::displacement(const EmotionVector& emotion, double* out) const {
  MIEN_ASSERT_EQ(network_.input_size(), static_cast<Eigen::Index>(kEmotionCount), "RbfModel: trained on six sliders");
  network_.evaluate_into(emotion.data(), out);
  // Same evaluation as finish() at the zero vector, so there the difference is exactly 0.
  for (Eigen::Index k = 0; k < network_.output_size(); ++k)
    out[k] = (out[k] - neutral_offset_(k)) * standard_values_(k);
}

std::vector<std::pair<std::string, double>> RbfModel::contributions(const EmotionVector& emotion) const {
  Eigen::VectorXd x(static_cast<Eigen::Index>(kEmotionCount));
  for (std::size_t k = 0; k < kEmotionCount; ++k) x(static_cast<Eigen::Index>(k)) = emotion[k];
  const Eigen::VectorXd g = network_.basis(x);
  std::vector<std::pair<std::string, double>> out;
  for (Eigen::Index j = 0; j < g.size(); ++j)
    out.emplace_back(static_cast<std::size_t>(j) < labels_.size() ? labels_[static_cast<std::size_t>(j)]
                                                                  : "centre " + std::to_string(j),
                     g(j));
  return out;
}

nlohmann::json RbfModel::to_json() const {
  auto rows = [](const Eigen::MatrixXd& m) {
    nlohmann::json a = nlohmann::json::array();
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      std::vector<double> r(static_cast<std::size_t>(m.cols()));
      for (Eigen::Index k = 0; k < m.cols(); ++k) r[static_cast<std::size_t>(k)] = m(i, k);
      a.push_back(r);
    }
    return a;
  };
  nlohmann::json j;
  j["format"] = "mien-model";
  j["version"] = 1;
  j["kind"] = kind_;
  j["emotions"] = std::vector<std::string>(kEmotionNames.begin(), kEmotionNames.end());
  j["schema"] = "fcp30";
  j["sigma"] = sigma();
  j["centres"] = rows(network_.centres());
  j["centre_labels"] = labels_;
  j["weights"] = rows(network_.weights());
  j["standard_values"] = std::vector<double>(standard_values_.data(), standard_values_.data() + standard_values_.size());
  j["training"] = training_;
  return j;
}

std::unique_ptr<RbfModel> RbfModel::from_json(const nlohmann::json& j, const std::string& file) {
  JsonValue top(j, file);
  top.expect_object();
  auto model = std::make_unique<RbfModel>();
  model->kind_ = top["kind"].string();
  if (model->kind_ != model_kind::rbn1 && model->kind_ != model_kind::rbn2)
    top["kind"].fail("is " + quote_for_message(model->kind_) + ", expected \"rbn1\" or \"rbn2\"");
  const double sigma = top["sigma"].number(kMinModelSigma, kMaxModelSigma);

  const Eigen::Index outputs = static_cast<Eigen::Index>(2 * Schema::fcp30().size());
  // Centres are slider vectors: inside the sliders' range.
  Eigen::MatrixXd centres = matrix_field(top["centres"], static_cast<Eigen::Index>(kEmotionCount),
                                         std::max(-kEmotionRange.min, kEmotionRange.max));
  Eigen::MatrixXd weights = matrix_field(top["weights"], outputs, kMaxModelWeight);
  if (weights.rows() != centres.rows())
    top["weights"].fail("has " + std::to_string(weights.rows()) + " rows but \"centres\" " +
                        std::to_string(centres.rows()) + " (one weight row per centre)");
  // A standard value is the spread of one coordinate's displacement over the
  // training set (base units), or 1 where the coordinate does not move.
  const std::vector<double> sv =
      top["standard_values"].numbers(static_cast<std::size_t>(outputs), kMinStandardValue, kMaxStandardValue);
  model->standard_values_ = Eigen::Map<const Eigen::VectorXd>(sv.data(), outputs);
  if (const auto labels_value = top.optional("centre_labels")) {
    JsonValue labels = *labels_value;
    labels.expect_array(static_cast<std::size_t>(centres.rows()));
    for (std::size_t i = 0; i < labels.size(); ++i) model->labels_.push_back(labels.at(i).string());
  }
  // Provenance only, shown to people: an object of at most a few levels (the reader's
  // depth limit already bounds any walk over it).
  if (const auto training = top.optional("training")) {
    if (!training->is_object()) training->fail("expected an object, got " + training->type_name());
    model->training_ = training->raw();
  }
  const Eigen::Index m = centres.rows();
  model->network_ = RbfNetwork::from_parts(std::move(centres), Eigen::VectorXd::Constant(m, sigma), std::move(weights));
  model->finish();
  return model;
}

}  // namespace mien
