#pragma once
// Expression models: emotion vector -> FCP displacements in normalized units.
//
// Every model knows the neutral face: all sliders at zero give zero displacement
// *exactly* (the paper's normalized-Gaussian network does not do that by itself; see
// README "The neutral face").
//
// Model file (JSON): {"format":"mien-model","version":1,"kind":"rbn1"|"rbn2"|...,
//   "emotions":[...paper order...], "schema":"fcp30", "sigma":..., "centres":[[6]...],
//   "weights":[[60]...], "standard_values":[60], "training":{"source":..., "samples":m,
//   "trained":"ISO date", ...}}

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "mien/rbf.h"
#include "mien/schema.h"
#include "mien/training_set.h"
#include "mien/types.h"

namespace mien {

class ExpressionModel {
 public:
  virtual ~ExpressionModel() = default;

  /// "rbn1", "rbn2", ...
  virtual std::string kind() const = 0;
  /// Normalized-unit displacement (2 * schema size values, de-standardized) for an
  /// emotion vector. Allocation-free; `out` has output_size() entries.
  virtual void displacement(const EmotionVector& emotion, double* out) const = 0;
  virtual std::size_t output_size() const = 0;
  /// For teaching: how much each training sample's basis function contributes at this
  /// input (normalized activations), with a label per sample. May be empty.
  virtual std::vector<std::pair<std::string, double>> contributions(const EmotionVector& emotion) const = 0;
  virtual nlohmann::json to_json() const = 0;

  /// Synthesized FCPs in pixels for a neutral face in pixels (eqs. 5-8).
  Shape synthesize(const Shape& neutral_pixels, const EmotionVector& emotion,
                   const Schema& schema = Schema::fcp30()) const;
};

struct TrainOptions {
  std::string kind = "rbn2";          ///< "rbn1", "rbn2", ...
  std::optional<double> sigma;        ///< none = the model's default / automatic choice
};

struct TrainResult {
  std::unique_ptr<ExpressionModel> model;
  RbfTrainReport report;
  std::size_t samples = 0;
  std::vector<std::string> notes;     ///< human-readable lines for the CLI / app
};

/// Trains a model. DataError (never a crash) for duplicate inputs, sigma <= 0, a
/// singular system, too few samples, or an unknown kind (listing the valid ones).
TrainResult train_model(const std::vector<TrainingSample>& samples, const TrainOptions& options,
                        const std::string& provenance = {});

/// Valid kinds for train_model, for messages and menus.
std::vector<std::string> model_kinds();

std::unique_ptr<ExpressionModel> load_model(const std::filesystem::path& path);
void save_model(const std::filesystem::path& path, const ExpressionModel& model);  ///< atomic

}  // namespace mien
