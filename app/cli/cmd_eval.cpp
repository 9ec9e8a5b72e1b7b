// mien eval: measure smile transfer on real faces (a face set in the London layout),
// and compare the project's models on a training set (docs/evaluation.md).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "cli/args.h"
#include "cli/cli.h"
#include "cli/json_output.h"
#include "mien/error.h"
#include "mien/evaluation.h"
#include "mien/face_frame.h"
#include "mien/face_set.h"
#include "mien/model.h"
#include "mien/paths.h"
#include "mien/training_set.h"

namespace mien::cli {
namespace {

constexpr const char* kDefaultTraining = "training/default.json";

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::vector<SmilePair> load_pairs(const std::filesystem::path& dir, const std::string& source) {
  if (!std::filesystem::is_regular_file(dir / "fcp30.csv"))
    throw FileError(dir.string(), "no fcp30.csv here: give a face set in the London layout with --data DIR "
                                  "(or --train DIR --test DIR); the default is the bundled London set, " +
                                      (data_dir() / "london").string());
  return smile_pairs(FaceSet::load(dir), source);
}

double subject_mean(const std::vector<double>& row) {
  double s = 0.0;
  for (double v : row) s += v;
  return s / static_cast<double>(row.size());
}

void print_results(const std::vector<PredictorResult>& results) {
  for (const auto& r : results) std::printf("%s\n", format_summary_line(r.name, r.summary).c_str());
  std::printf("\n%s", format_results_table(results).c_str());
  // Paired against the paper's pipeline, subject by subject (same test subjects, same
  // order): how many does each predictor serve better?
  const PredictorResult* paper = nullptr;
  for (const auto& r : results)
    if (r.name == "paper") paper = &r;
  if (!paper) return;
  std::printf("\nPaired with paper, per test subject (mean error over the 30 points):\n");
  for (const auto& r : results) {
    if (&r == paper || r.per_subject.size() != paper->per_subject.size()) continue;
    int better = 0, worse = 0;
    for (std::size_t i = 0; i < r.per_subject.size(); ++i) {
      const double a = subject_mean(r.per_subject[i]), b = subject_mean(paper->per_subject[i]);
      better += a < b - 1e-12;
      worse += a > b + 1e-12;
    }
    std::printf("  %-22s better for %2d, worse for %2d, tied %2d\n", r.name.c_str(), better, worse,
                static_cast<int>(r.per_subject.size()) - better - worse);
  }
}

/// The same results as one JSON document: per predictor the summary, and the paired
/// comparison with the paper's pipeline.
Json results_json(const std::vector<PredictorResult>& results) {
  const PredictorResult* paper = nullptr;
  for (const auto& r : results)
    if (r.name == "paper") paper = &r;
  Json list = Json::array();
  for (const auto& r : results) {
    const auto& s = r.summary;
    Json item{{"name", r.name},
              {"subjects", s.subjects},
              {"mean", s.mean},
              {"median", s.median},
              {"p95", s.p95},
              {"mouth", s.mouth},
              {"brows", s.brows},
              {"eyes", s.eyes}};
    if (paper && &r != paper && r.per_subject.size() == paper->per_subject.size()) {
      int better = 0, worse = 0;
      for (std::size_t i = 0; i < r.per_subject.size(); ++i) {
        const double a = subject_mean(r.per_subject[i]), b = subject_mean(paper->per_subject[i]);
        better += a < b - 1e-12;
        worse += a > b + 1e-12;
      }
      item["paired_with_paper"] = {{"better", better},
                                   {"worse", worse},
                                   {"tied", static_cast<int>(r.per_subject.size()) - better - worse}};
    }
    list.push_back(std::move(item));
  }
  return list;
}

std::vector<PredictorSpec> pick_predictors(const std::vector<PredictorSpec>& all, const std::optional<std::string>& names) {
  if (!names) return all;
  std::vector<PredictorSpec> out;
  for (const auto& n : split_list(*names)) {
    bool found = false;
    for (const auto& p : all)
      if (p.name == n) out.push_back(p), found = true;
    if (!found) {
      std::string valid;
      for (const auto& p : all) valid += (valid.empty() ? "" : ", ") + p.name;
      throw UsageError("--predictors: unknown predictor \"" + n + "\" (valid: " + valid + ")");
    }
  }
  return out;
}

// ---- model comparison on a training set -------------------------------------------------

double mean_point_distance(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i + 1 < a.size(); i += 2) s += std::hypot(a[i] - b[i], a[i + 1] - b[i + 1]);
  return s / static_cast<double>(a.size() / 2);
}

bool single_emotion(const EmotionVector& e) {
  int n = 0;
  for (double v : e) n += v != 0.0;
  return n == 1;
}

/// Leave-one-out over the single-emotion samples: retrain without the sample, predict
/// it, mean per-point distance (base units).
void print_leave_one_out(const std::vector<TrainingSample>& samples, const std::vector<std::string>& kinds) {
  std::printf("Leave-one-out on the degree samples (mean per-point distance, base units; retrained per sample)\n");
  std::printf("| %-8s | %7s | %8s | %8s | %8s | %s\n", "model", "samples", "mean", "max", "failed", "worst sample");
  std::printf("|----------|---------|----------|----------|----------|-------------\n");
  for (const auto& kind : kinds) {
    double sum = 0.0, worst = 0.0;
    std::string worst_name;
    int n = 0, failed = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!single_emotion(samples[i].emotion)) continue;
      std::vector<TrainingSample> rest;
      for (std::size_t j = 0; j < samples.size(); ++j)
        if (j != i) rest.push_back(samples[j]);
      try {
        TrainOptions o;
        o.kind = kind;
        const auto r = train_model(rest, o);
        std::vector<double> out(r.model->output_size());
        r.model->displacement(samples[i].emotion, out.data());
        const double d = mean_point_distance(out, samples[i].displacement);
        sum += d;
        ++n;
        if (d > worst) worst = d, worst_name = format_emotion(samples[i].emotion);
      } catch (const DataError&) {
        ++failed;  // e.g. a model that needs the left-out sample's emotion
      }
    }
    std::printf("| %-8s | %7d | %8.4f | %8.4f | %8d | %s\n", kind.c_str(), n, n ? sum / n : 0.0, worst, failed,
                worst_name.c_str());
  }
  std::printf("\n");
}

/// Response along happy -> sad: mouth corners' and inner brows' vertical motion.
void print_mixture_path(const std::vector<TrainingSample>& samples, const std::vector<std::string>& kinds,
                        int from, int to) {
  const Schema& schema = Schema::fcp30();
  const auto y = [&](const std::vector<double>& d, const char* name) {
    return d[2 * static_cast<std::size_t>(schema.index_of(name)) + 1];
  };
  std::printf("Mixture path %s -> %s: emotion = (1-t) %s + t %s. corners = mean vertical motion of the mouth "
              "corners, brows = of the inner brow ends (base units, + = up)\n",
              std::string(kEmotionNames[static_cast<std::size_t>(from)]).c_str(),
              std::string(kEmotionNames[static_cast<std::size_t>(to)]).c_str(),
              std::string(kEmotionNames[static_cast<std::size_t>(from)]).c_str(),
              std::string(kEmotionNames[static_cast<std::size_t>(to)]).c_str());
  std::vector<std::unique_ptr<ExpressionModel>> models;
  std::printf("| %4s |", "t");
  for (const auto& k : kinds) {
    TrainOptions o;
    o.kind = k;
    models.push_back(train_model(samples, o).model);
    std::printf(" %8s corners | %8s brows |", k.c_str(), k.c_str());
  }
  std::printf("\n|------|");
  for (std::size_t i = 0; i < kinds.size(); ++i) std::printf("------------------|----------------|");
  std::printf("\n");
  for (int i = 0; i <= 10; ++i) {
    const double t = 0.1 * i;
    EmotionVector e{};
    e[static_cast<std::size_t>(from)] = 1.0 - t;
    e[static_cast<std::size_t>(to)] = t;
    std::printf("| %4.1f |", t);
    for (const auto& m : models) {
      std::vector<double> d(m->output_size());
      m->displacement(e, d.data());
      std::printf(" %16.4f | %14.4f |", 0.5 * (y(d, "mouth.L.corner") + y(d, "mouth.R.corner")),
                  0.5 * (y(d, "brow.L.inner") + y(d, "brow.R.inner")));
    }
    std::printf("\n");
  }
  std::printf("\n");
}

int compare_models(const ArgParser& p) {
  const std::string path = p.value_or("training", asset_path(kDefaultTraining).string());
  const auto samples = read_training_set(path).training_samples();
  const auto kinds = p.has("models") ? split_list(*p.value("models")) : model_kinds();
  std::printf("training set %s: %zu samples\n\n", path.c_str(), samples.size());
  print_leave_one_out(samples, kinds);
  print_mixture_path(samples, kinds, emotion_index("happy"), emotion_index("sad"));
  print_mixture_path(samples, kinds, emotion_index("happy"), emotion_index("surprised"));
  return 0;
}

}  // namespace

int cmd_eval(const Args& args) {
  ArgParser p("eval",
              "Measure smile transfer on real faces: predict each test subject's smile FCPs from its neutral "
              "FCPs with predictors trained on OTHER subjects, and compare with the real smile, each in its own "
              "face frame, in units of base.");
  p.option("data", "DIR", "face set in the London layout (fcp30.csv + images/); default: the bundled London set (data/london)")
      .option("folds", "K", "cross-validation by subject with K folds (default 10)")
      .option("train", "DIR", "fixed split: train on this face set...")
      .option("test", "DIR", "...and test on this one (no subject may be in both)")
      .option("source", "NAME", "annotation source to use (default dlib)")
      .option("predictors", "LIST", "comma-separated predictor names (default: all)")
      .option("models", "LIST", "model kinds to include (default: every kind the project offers)")
      .option("sigma", "paper|auto", "RBF width of rbn1 when trained on the training subjects: the paper's (default, "
                                      "like the bundled models) or by leave-one-out")
      .flag("compare-models", "instead: compare the model kinds on a training set (leave-one-out on the degree "
                              "samples, mixture paths happy->sad and happy->surprised)")
      .option("training", "SET", "training set for --compare-models (default: the bundled default set)")
      .flag("json", "print the results as one JSON document on stdout (units of base; not with --compare-models)")
      .epilog("Examples:\n  mien eval --data data/london --folds 10\n"
              "  mien eval --train setA --test setB --predictors none,paper\n  mien eval --compare-models");
  if (!p.parse(args)) return 0;
  if (p.has("compare-models")) {
    if (p.has("json")) throw UsageError("--json is offered for the smile-transfer evaluation, not --compare-models");
    return compare_models(p);
  }
  const bool json = p.has("json");
  Json doc{{"command", "eval"}};

  const std::string source = p.value_or("source", "dlib");
  const auto kinds = p.has("models") ? split_list(*p.value("models")) : model_kinds();
  const std::string sigma = p.value_or("sigma", "paper");
  if (sigma != "paper" && sigma != "auto") throw UsageError("--sigma must be paper or auto, got \"" + sigma + "\"");
  const auto predictors = pick_predictors(standard_predictors(kinds, sigma == "auto"), p.value("predictors"));

  std::vector<PredictorResult> results;
  if (p.has("train") || p.has("test")) {
    if (p.has("folds") || p.has("data")) throw UsageError("--train/--test is a fixed split: leave out --folds and --data");
    const auto train = load_pairs(p.required("train"), source);
    const auto test = load_pairs(p.required("test"), source);
    if (json)
      doc.update(Json{{"mode", "split"}, {"train", p.required("train")}, {"test", p.required("test")},
                      {"train_subjects", train.size()}, {"test_subjects", test.size()}, {"source", source}});
    else
      std::printf("fixed split: train %zu subjects (%s), test %zu subjects (%s), source %s\n", train.size(),
                  p.required("train").c_str(), test.size(), p.required("test").c_str(), source.c_str());
    results = evaluate_split(train, test, predictors);
  } else {
    const std::string dir = p.value_or("data", (data_dir() / "london").string());
    const int folds = p.int_value("folds", 10);
    if (folds < 2) throw UsageError("--folds must be at least 2 (cross-validation needs a part to test)");
    const auto pairs = load_pairs(dir, source);
    if (static_cast<std::size_t>(folds) > pairs.size())
      throw UsageError("--folds " + std::to_string(folds) + ": more folds than the " + std::to_string(pairs.size()) +
                       " subjects in " + dir);
    if (json)
      doc.update(Json{{"mode", "cross-validation"}, {"data", dir}, {"folds", folds}, {"subjects", pairs.size()},
                      {"source", source}});
    else
      std::printf("%d-fold cross-validation by subject: %zu subjects from %s, source %s\n", folds, pairs.size(),
                  dir.c_str(), source.c_str());
    results = evaluate_cross_validation(pairs, predictors, folds);
  }
  if (json) {
    doc["units"] = "base";
    doc["predictors"] = results_json(results);
    print_json(doc);
    return 0;
  }
  print_results(results);
  return 0;
}

}  // namespace mien::cli
