// Running predictors over folds or a fixed split, and printing the table (evaluation.h).

#include <cstdio>
#include <set>

#include "mien/error.h"
#include "mien/evaluation.h"

namespace mien {
namespace {

void add_errors(PredictorResult& r, const SmilePair& test, const Shape& predicted, const Schema& schema) {
  r.per_subject.push_back(smile_frame_errors(predicted, test.smile, schema));
  r.subjects.push_back(test.subject);
}

}  // namespace

std::vector<PredictorResult> evaluate_cross_validation(const std::vector<SmilePair>& pairs,
                                                       const std::vector<PredictorSpec>& predictors, int folds,
                                                       const Schema& schema) {
  const std::vector<int> fold = assign_folds_by_subject(pairs, folds);
  std::vector<PredictorResult> results(predictors.size());
  for (std::size_t p = 0; p < predictors.size(); ++p) results[p].name = predictors[p].name;
  for (int f = 0; f < folds; ++f) {
    std::vector<SmilePair> train, test;
    for (std::size_t i = 0; i < pairs.size(); ++i) (fold[i] == f ? test : train).push_back(pairs[i]);
    for (std::size_t p = 0; p < predictors.size(); ++p) {
      const SmilePredictFn predict = predictors[p].train(train);
      for (const auto& t : test) add_errors(results[p], t, predict(t), schema);
    }
  }
  for (auto& r : results) r.summary = summarize_errors(r.per_subject, schema);
  return results;
}

std::vector<PredictorResult> evaluate_split(const std::vector<SmilePair>& train, const std::vector<SmilePair>& test,
                                            const std::vector<PredictorSpec>& predictors, const Schema& schema) {
  std::set<std::string> train_ids;
  for (const auto& p : train) train_ids.insert(p.subject);
  for (const auto& p : test)
    if (train_ids.count(p.subject))
      throw DataError("evaluation split: subject " + p.subject + " is in both the training and the test set");
  std::vector<PredictorResult> results;
  for (const auto& spec : predictors) {
    PredictorResult r;
    r.name = spec.name;
    const SmilePredictFn predict = spec.train(train);
    for (const auto& t : test) add_errors(r, t, predict(t), schema);
    r.summary = summarize_errors(r.per_subject, schema);
    results.push_back(std::move(r));
  }
  return results;
}

std::vector<PredictorSpec> standard_predictors(const std::vector<std::string>& kinds, bool auto_sigma,
                                               const Schema& schema) {
  std::vector<PredictorSpec> out = {none_predictor(),
                                    paper_predictor(),
                                    paper_no_rotation_predictor(),
                                    paper_no_scale_predictor(),
                                    paper_no_standardize_predictor(),
                                    adaptive_predictor(schema),
                                    regressed_predictor(schema)};
  for (const auto& k : kinds) out.push_back(model_predictor(k, auto_sigma, schema));
  for (const auto& k : kinds) out.push_back(model_best_degree_predictor(k, auto_sigma, schema));
  return out;
}

std::string format_results_table(const std::vector<PredictorResult>& results) {
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "| %-22s | %8s | %6s | %6s | %6s | %6s | %6s | %6s |\n", "predictor", "subjects",
                "mean", "median", "p95", "mouth", "brows", "eyes");
  out += buf;
  out += "|------------------------|----------|--------|--------|--------|--------|--------|--------|\n";
  for (const auto& r : results) {
    const auto& s = r.summary;
    std::snprintf(buf, sizeof buf, "| %-22s | %8zu | %6.4f | %6.4f | %6.4f | %6.4f | %6.4f | %6.4f |\n",
                  r.name.c_str(), s.subjects, s.mean, s.median, s.p95, s.mouth, s.brows, s.eyes);
    out += buf;
  }
  return out;
}

}  // namespace mien
