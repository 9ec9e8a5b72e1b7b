#pragma once
// The paper's two models, RBN1 (degrees) and RBN2 (mixtures): one normalized-Gaussian
// RBF network (rbf.h) from emotion vectors to standardized FCP displacements.
//
//   displacement(x) = (s(x) - s(0)) * standard_values        (per coordinate)
//
// Standardization (the paper's 4th step): each of the 60 coordinates is divided by its
// standard value, the population standard deviation of that coordinate over the
// training displacements (1 where it is zero). For an exactly interpolating network it
// changes nothing after de-standardization (the solve is linear in the targets, column
// by column); it is kept because it is the paper's pipeline and keeps the stored
// weights O(1) per coordinate.
//
// The neutral face. Training adds a sample at the zero vector with zero displacement,
// so the network interpolates the neutral face like any other sample (without it, s(0)
// would be a blend of the weakest degrees: normalization makes the basis sum to one).
// Interpolation is exact only to rounding (~1e-15), so the model subtracts s(0) as
// well: then all-zero sliders give 0 - 0 = exactly zero, bit for bit, and the map stays
// continuous (a short-circuit "if all sliders are zero return 0" would put a jump of
// the rounding size at the origin and hide the network's own answer there). The shift
// moves every other output by the same ~1e-15, far below any tolerance.

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mien/model.h"
#include "mien/rbf.h"

namespace mien {

class RbfModel final : public ExpressionModel {
 public:
  /// Trains kind "rbn1" or "rbn2" (see train_model in model.h for the rules).
  static TrainResult train(const std::vector<TrainingSample>& samples, const TrainOptions& options,
                           const std::string& provenance);
  /// Rebuilds from a model file's JSON (kind "rbn1"/"rbn2"). FileError naming `file` and
  /// the field for a missing, mistyped, non-finite or out-of-range value.
  static std::unique_ptr<RbfModel> from_json(const nlohmann::json& j, const std::string& file = "model");

  std::string kind() const override { return kind_; }
  void displacement(const EmotionVector& emotion, double* out) const override;
  std::size_t output_size() const override { return static_cast<std::size_t>(network_.output_size()); }
  /// Normalized basis activation of each centre (label, g_j(x)), summing to 1.
  std::vector<std::pair<std::string, double>> contributions(const EmotionVector& emotion) const override;
  nlohmann::json to_json() const override;

  const RbfNetwork& network() const { return network_; }
  const Eigen::VectorXd& standard_values() const { return standard_values_; }
  const std::vector<std::string>& centre_labels() const { return labels_; }
  double sigma() const { return network_.sigmas()(0); }
  const nlohmann::json& training_info() const { return training_; }

 private:
  void finish();  // computes the neutral offset s(0)

  std::string kind_;
  RbfNetwork network_;               // standardized outputs
  Eigen::VectorXd standard_values_;  // 2N
  Eigen::VectorXd neutral_offset_;   // s(0), standardized units
  std::vector<std::string> labels_;  // one per centre
  nlohmann::json training_;
};

}  // namespace mien
