#pragma once
// The "additive" model: one model for degrees AND mixtures (argued and measured in
// docs/evaluation.md).
//
//   d(x) = sum_e f_e(x_e)  +  g(x) * sum_j w_j exp(-|x - c_j|^2 / (2 sigma^2))
//
// f_e: emotion e's degree curve, a monotone piecewise-cubic Hermite interpolant
//      (Fritsch-Carlson / PCHIP, per output coordinate) through (0, 0) and the
//      single-emotion samples of e, continued linearly with its end slopes beyond the
//      first and last knot. An emotion with no samples contributes nothing.
// g:   the mixing gate sum_{a<b} x_a^2 x_b^2, which is exactly zero whenever at most one
//      slider is non-zero. The Gaussian correction is fitted to the residuals of the
//      mixed samples (two or more non-zero sliders), so it reproduces them exactly and
//      can never change a single-emotion result.
//
// Properties (tests/core/test_model_additive.cpp): every training sample reproduced; all
// sliders zero gives zero exactly; other sliders zero gives exactly f_e; each slider's
// response is C1 and, coordinate by coordinate, monotone wherever its samples are.
// Displacements in normalized units (base), like every ExpressionModel.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mien/model.h"

namespace mien {

/// One emotion's degree curve: knots t_0 = 0 < t_1 < ... with values (t_0 gives zero).
struct DegreeCurve {
  std::vector<double> degrees;                 ///< ascending, degrees[0] == 0
  std::vector<std::vector<double>> values;     ///< per knot, output_size values
  std::vector<std::vector<double>> slopes;     ///< PCHIP derivatives at the knots
  std::vector<std::string> sources;            ///< per knot (empty for the neutral knot)
};

class AdditiveModel final : public ExpressionModel {
 public:
  static constexpr const char* kKind = model_kind::additive;

  std::string kind() const override { return kKind; }
  void displacement(const EmotionVector& emotion, double* out) const override;
  std::size_t output_size() const override { return output_size_; }
  /// Share of each part (a degree curve per active slider, the mixture correction) in
  /// the output's length, summing to 1 (empty at the neutral input).
  std::vector<std::pair<std::string, double>> contributions(const EmotionVector& emotion) const override;
  nlohmann::json to_json() const override;

  /// Emotion e's curve alone, f_e(t) (output_size values). For teaching and tests.
  std::vector<double> curve_value(std::size_t emotion, double t) const;
  const DegreeCurve& curve(std::size_t emotion) const { return curves_[emotion]; }
  std::size_t mixture_count() const { return static_cast<std::size_t>(mix_centres_.rows()); }
  double correction_sigma() const { return sigma_; }

  /// Trains from samples. DataError for no samples, inconsistent displacement sizes,
  /// non-finite values, negative sliders, duplicate inputs (naming both sources), a
  /// non-zero displacement at the all-zero input, sigma <= 0, or a singular correction
  /// system. `sigma` is the correction kernel's width (default: see .cpp).
  /// `run`: threads and progress/cancel (training_progress.h) for the correction system.
  static TrainResult train(const std::vector<TrainingSample>& samples, std::optional<double> sigma,
                           const std::string& provenance, const RbfSolveOptions& run = {});
  /// Rebuilds from a model file's JSON (kind "additive"). FileError naming `file` and the
  /// field for a missing, mistyped, non-finite or out-of-range value.
  static std::unique_ptr<AdditiveModel> from_json(const nlohmann::json& j, const std::string& file = "model");

 private:
  void finish_curves();  // computes slopes from knots

  std::size_t output_size_ = 0;
  std::array<DegreeCurve, kEmotionCount> curves_;
  Eigen::MatrixXd mix_centres_;  // k x 6
  Eigen::MatrixXd mix_weights_;  // k x output_size
  std::vector<std::string> mix_sources_;
  double sigma_ = 0.0;
  nlohmann::json training_;
};

/// PCHIP (Fritsch-Carlson with the Fritsch-Butland harmonic mean, SciPy's
/// PchipInterpolator) derivatives at strictly ascending knots x for values y. Two knots
/// give the secant. Exposed for tests.
std::vector<double> pchip_slopes(const std::vector<double>& x, const std::vector<double>& y);

/// The mixing gate sum_{a<b} x_a^2 x_b^2.
double mixing_gate(const EmotionVector& x);

}  // namespace mien
