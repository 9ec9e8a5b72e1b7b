// Expression models: the common part (synthesis, kinds, training dispatch). See model.h.
#include "mien/model.h"

#include <algorithm>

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

/// Automatic sigma leaves one training point out at a time, so it needs two or more
/// besides the neutral the network adds. Refused here, in the user's own counts: five
/// smiles all labelled happy=1 average into one point, and the leave-one-out search's
/// own "needs at least 3 samples (got 2)" read as nonsense to a walk-through.
void require_two_settings(const std::vector<TrainingSample>& given, const std::vector<TrainingSample>& samples,
                          const std::string& kind, bool averaging) {
  std::vector<EmotionVector> settings;
  for (const TrainingSample& s : samples) {
    const bool zero = std::all_of(s.emotion.begin(), s.emotion.end(), [](double v) { return v == 0.0; });
    const bool rbn2_skips = kind == model_kind::rbn2 && std::count(s.emotion.begin(), s.emotion.end(), 1.0) != 1;
    if (zero || rbn2_skips || std::find(settings.begin(), settings.end(), s.emotion) != settings.end()) continue;
    settings.push_back(s.emotion);
  }
  if (settings.size() != 1) return;  // none: training names that problem itself
  std::size_t at_it = 0;
  for (const TrainingSample& s : given) at_it += s.emotion == settings[0];
  if (at_it > 1 && !averaging) return;  // training refuses the duplicates first, and says how to average them
  throw DataError("model training (" + kind + "): automatic sigma needs samples at 2 or more different emotion "
                  "settings; " + std::to_string(at_it) + (at_it == 1 ? " usable sample, at " : " usable samples, all at ") +
                  format_emotion(settings[0]) + (at_it > 1 ? " (averaged into 1)" : "") +
                  ": label photos at other settings, or set sigma yourself (mien train --sigma, or untick the "
                  "Train panel's automatic sigma)");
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
  if (options.kind == model_kind::rbn1 || options.kind == model_kind::rbn2) {
    if (options.auto_sigma) require_two_settings(given, samples, options.kind, options.average_duplicates);
    return with_notes(RbfModel::train(samples, options, provenance));
  }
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
