// Expression models: the common part (synthesis, kinds, training dispatch). See model.h.
#include "mien/model.h"

#include <nlohmann/json.hpp>

#include "mien/duplicate_samples.h"
#include "mien/error.h"
#include "mien/face_frame.h"
#include "mien/model_additive.h"
#include "mien/model_rbf.h"

namespace mien {

std::vector<double> ExpressionModel::displacement_vector(const EmotionVector& emotion) const {
  std::vector<double> out(output_size());
  displacement(emotion, out.data());
  return out;
}

Shape ExpressionModel::synthesize(const Shape& neutral_pixels, const EmotionVector& emotion,
                                  const Schema& schema) const {
  const std::vector<double> d = displacement_vector(emotion);
  Shape out = apply_normalized_displacement(neutral_pixels, d, schema);
  // Normalizing and de-normalizing round-trips a point only to ~1e-13 px. A point the
  // model does not move keeps its pixel position exactly, so all-zero sliders give back
  // the neutral FCPs bit for bit (and the warp the input image exactly).
  for (std::size_t i = 0; i < out.size() && 2 * i + 1 < d.size(); ++i)
    if (d[2 * i] == 0.0 && d[2 * i + 1] == 0.0) out[i] = neutral_pixels[i];
  return out;
}

std::vector<std::string> model_kinds() { return {model_kind::rbn1, model_kind::rbn2, model_kind::additive}; }

std::optional<double> paper_sigma(const std::string& kind) {
  if (kind == model_kind::rbn1) return 0.5;  // Table 1 of the paper
  if (kind == model_kind::rbn2) return 1.0;
  return std::nullopt;
}

namespace {

std::string kind_list() {
  std::string s;
  for (const std::string& k : model_kinds()) s += (s.empty() ? "" : ", ") + k;
  return s;
}

}  // namespace

TrainResult train_model(const std::vector<TrainingSample>& given, const TrainOptions& options,
                        const std::string& provenance) {
  // Samples sharing an emotion vector become one (their mean) before any kind sees
  // them, so every kind combines them alike (duplicate_samples.h).
  std::vector<std::string> averaged;
  std::vector<TrainingSample> combined;
  if (options.average_duplicates) {
    for (const DuplicateGroup& g : find_duplicate_samples(given)) averaged.push_back(describe_averaging(g));
    if (!averaged.empty()) combined = average_duplicate_samples(given);
  }
  const std::vector<TrainingSample>& samples = averaged.empty() ? given : combined;
  auto with_notes = [&averaged](TrainResult r) {
    r.notes.insert(r.notes.begin(), averaged.begin(), averaged.end());
    return r;
  };
  if (options.kind == model_kind::rbn1 || options.kind == model_kind::rbn2)
    return with_notes(RbfModel::train(samples, options, provenance));
  if (options.kind == model_kind::additive) {
    // The additive model has its own sigma rule (model_additive.h); LOO is RBF-only.
    RbfSolveOptions run;
    run.threads = options.threads;
    run.progress = options.progress;
    TrainResult r = AdditiveModel::train(samples, options.auto_sigma ? std::nullopt : options.sigma, provenance, run);
    if (options.auto_sigma) r.notes.push_back("automatic sigma applies to rbn1/rbn2 only; additive used its default");
    return with_notes(std::move(r));
  }
  throw DataError("unknown model kind \"" + options.kind + "\" (valid: " + kind_list() + ")");
}

}  // namespace mien
