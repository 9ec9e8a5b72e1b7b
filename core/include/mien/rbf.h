#pragma once
// The paper's RBF network (eqs. 2-4): normalized Gaussian basis with centres at the
// training inputs, exact interpolation by solving A W = F for all outputs at once,
// A_ij = g_j(x_i). Written here rather than taken from a library because it *is* the
// method being reproduced (the normalization, the centre choice, the conditioning
// report all matter to the results); the linear algebra is Eigen's.

#include <Eigen/Dense>

namespace mien {

struct RbfTrainReport {
  double sigma = 0.0;
  double min_input_distance = 0.0;  ///< the paper's guidance range for sigma
  double max_input_distance = 0.0;
  double condition_number = 0.0;    ///< 2-norm condition of A (from its SVD)
  double max_training_error = 0.0;  ///< max |s(x_i) - f_i| after the solve
  double seconds = 0.0;             ///< wall time of the training
};

class RbfNetwork {
 public:
  RbfNetwork() = default;
  /// inputs: m x n (one training input per row), targets: m x n'. DataError when
  /// m == 0, sizes disagree, sigma <= 0 or non-finite, two inputs coincide (naming
  /// the rows), or A is numerically singular (reporting its condition number).
  static RbfNetwork train(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& targets,
                          double sigma, RbfTrainReport* report = nullptr);
  /// Rebuilds a trained network from stored parts (model files). Validates shapes.
  static RbfNetwork from_parts(Eigen::MatrixXd centres, Eigen::VectorXd sigmas,
                               Eigen::MatrixXd weights);

  /// Normalized basis activations g_j(x), summing to 1 (m values).
  Eigen::VectorXd basis(const Eigen::VectorXd& x) const;
  /// s(x) (n' values).
  Eigen::VectorXd evaluate(const Eigen::VectorXd& x) const;
  /// Allocation-free variant for the interactive loop; `out` must have n' entries.
  void evaluate_into(const double* x, double* out) const;

  const Eigen::MatrixXd& centres() const { return centres_; }  ///< m x n
  const Eigen::VectorXd& sigmas() const { return sigmas_; }    ///< m
  const Eigen::MatrixXd& weights() const { return weights_; }  ///< m x n'
  Eigen::Index input_size() const { return centres_.cols(); }
  Eigen::Index output_size() const { return weights_.cols(); }

 private:
  Eigen::MatrixXd centres_;
  Eigen::VectorXd sigmas_;
  Eigen::MatrixXd weights_;
  Eigen::RowVectorXd inv_two_sigma_sq_;  // cached 1 / (2 sigma_j^2)
};

/// Min and max Euclidean distance between distinct rows of `inputs`.
std::pair<double, double> input_distance_range(const Eigen::MatrixXd& inputs);

}  // namespace mien
