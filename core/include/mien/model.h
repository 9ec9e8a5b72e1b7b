#pragma once
// Expression models: emotion vector -> FCP displacements in normalized units.
//
// Every model knows the neutral face: all sliders at zero give zero displacement
// *exactly* (the paper's normalized-Gaussian network does not do that by itself; see
// model_rbf.h and assets/training/README.md "The neutral face").
//
// Model file (JSON, version 1):
//   {"format":"mien-model", "version":1, "kind":"rbn1"|"rbn2"|"additive",
//    "emotions":[the paper's order, binding], "schema":"fcp30", ...kind-specific...,
//    "training":{"source":..., "samples":m (trained on), "source_samples":(offered),
//                "origins":{"measured":a,"authored":b,"annotated":c}, "trained":"ISO date",
//                "sigma_choice", "condition_number", "min/max_input_distance",
//                "max_training_error_base", "neutral", "notes"}}
// Written with save_model: identifying fields first, one weight row per line.
// For rbn1/rbn2 the kind-specific part is
//    "sigma":s, "centres":[[6 numbers] x m+1], "centre_labels":[m+1 strings],
//    "weights":[[60 numbers] x m+1] (standardized units), "standard_values":[60].

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "mien/rbf.h"
#include "mien/schema.h"
#include "mien/sigma_selection.h"
#include "mien/training_progress.h"
#include "mien/training_set.h"
#include "mien/types.h"

namespace mien {

/// The model kinds, as model files, `mien train --kind` and the app's Train view name
/// them. Code compares against these, never against the spelled-out names.
namespace model_kind {
inline constexpr const char* rbn1 = "rbn1";          ///< the paper's RBN1: degrees of each emotion
inline constexpr const char* rbn2 = "rbn2";          ///< the paper's RBN2: the six emotions at full strength
inline constexpr const char* additive = "additive";  ///< degree curves plus a mixture correction (the default)
}  // namespace model_kind

class ExpressionModel {
 public:
  virtual ~ExpressionModel() = default;

  /// One of model_kind's names.
  virtual std::string kind() const = 0;
  /// Normalized-unit displacement (2 * schema size values, de-standardized) for an
  /// emotion vector. Allocation-free; `out` has output_size() entries.
  virtual void displacement(const EmotionVector& emotion, double* out) const = 0;
  virtual std::size_t output_size() const = 0;
  /// For teaching: how much each training sample's basis function contributes at this
  /// input (normalized activations), with a label per sample. May be empty.
  virtual std::vector<std::pair<std::string, double>> contributions(const EmotionVector& emotion) const = 0;
  virtual nlohmann::json to_json() const = 0;

  /// displacement() into a new vector (convenience; allocates).
  std::vector<double> displacement_vector(const EmotionVector& emotion) const;

  /// Synthesized FCPs in pixels for a neutral face in pixels (eqs. 5-8).
  Shape synthesize(const Shape& neutral_pixels, const EmotionVector& emotion,
                   const Schema& schema = Schema::fcp30()) const;
};

struct TrainOptions {
  std::string kind = model_kind::rbn2;  ///< one of model_kind's names
  /// Given width. None = the kind's paper default (rbn1 0.5, rbn2 1), unless auto_sigma.
  std::optional<double> sigma;
  /// Pick sigma by leave-one-out cross-validation (sigma_selection.h); ignores `sigma`.
  bool auto_sigma = false;
  int sigma_grid = 25;                ///< number of sigmas the automatic choice scores
  /// Samples with the same emotion vector: false = DataError naming both (an
  /// interpolating network cannot give two outputs for one input); true = average
  /// their displacements first (the paper's mean displacement), for every kind alike,
  /// one note per group in the result (duplicate_samples.h).
  bool average_duplicates = false;
  /// Threads for the kernel matrix, the factorization and the training error: 0 = every
  /// hardware thread, 1 = the calling thread only. The result does not depend on it
  /// beyond rounding (the factorization's sums are split differently).
  int threads = 0;
  /// Progress and cancel (training_progress.h): called on the calling thread; return
  /// false to stop, and train_model throws TrainingCancelled. May be empty.
  TrainingCallback progress;
};

struct TrainResult {
  std::unique_ptr<ExpressionModel> model;
  TrainReport report;
  std::size_t samples = 0;            ///< training samples used (without the added neutral)
  std::vector<std::string> notes;     ///< human-readable lines for the CLI / app
  std::optional<SigmaSearch> sigma_search;  ///< the LOO table when sigma was automatic
};

/// Trains a model from training samples (normalized displacements). rbn1 uses every
/// sample; rbn2 only the samples at full strength of one emotion (the others are
/// listed in the notes). DataError (never a crash) for duplicate inputs, sigma <= 0, a
/// singular system, no usable samples, a non-zero displacement at the all-zero
/// emotion, mismatched displacement sizes, or an unknown kind (listing the valid ones).
/// `provenance` is recorded in the model file (e.g. the training set's path).
/// TrainingCancelled when options.progress returned false.
TrainResult train_model(const std::vector<TrainingSample>& samples, const TrainOptions& options,
                        const std::string& provenance = {});

/// Valid kinds for train_model, for messages and menus.
std::vector<std::string> model_kinds();

/// The paper's sigma for a kind (rbn1 0.5, rbn2 1); nullopt for kinds without one.
std::optional<double> paper_sigma(const std::string& kind);

/// Rebuilds a model from its JSON. FileError naming `file` and the bad field: every
/// number is checked for finiteness and range, and the model is refused when its
/// outputs within the sliders' range cannot be a face.
std::unique_ptr<ExpressionModel> model_from_json(const nlohmann::json& j, const std::string& file = "model");

/// FileError(path, problem) for a missing/unreadable file, bad JSON, wrong format or
/// version, wrong emotion order or schema, mismatched shapes, non-finite numbers.
std::unique_ptr<ExpressionModel> load_model(const std::filesystem::path& path);
/// load_model's parser on text in memory (load_model reads the file and calls the same
/// checks); `name` is the file named in messages.
std::unique_ptr<ExpressionModel> parse_model(const std::string& text, const std::string& name);
/// Atomic (paths.h write_file_atomically). FileError on failure; the target is untouched.
void save_model(const std::filesystem::path& path, const ExpressionModel& model);

}  // namespace mien
