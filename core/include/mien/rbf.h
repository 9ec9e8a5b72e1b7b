#pragma once
// The paper's RBF network (eqs. 2-4): normalized Gaussian basis with centres at the
// training inputs, exact interpolation by solving A W = F for all outputs at once,
// A_ij = g_j(x_i). Written here rather than taken from a library because it *is* the
// method being reproduced (the normalization, the centre choice, the conditioning
// report all matter to the results); the linear algebra is Eigen's.
//
// Numerics: every evaluation subtracts the smallest exponent before exp() (the
// log-sum-exp shift), which leaves the normalized basis unchanged but keeps it finite
// far from every centre, where the plain quotient would be 0/0.

#include <utility>

#include <Eigen/Dense>

#include "mien/training_progress.h"

namespace mien {

/// What a training measured, for every model kind (train_model's TrainResult, the CLI's
/// report, the app's Train view). Each kind solves a Gaussian RBF system (RBN1/RBN2 the
/// whole model, the additive model its mixture correction), so the fields describe it.
struct TrainReport {
  double sigma = 0.0;
  double min_input_distance = 0.0;  ///< the paper's guidance range for sigma
  double max_input_distance = 0.0;
  /// 2-norm condition of A, exact (from its SVD) up to kExactConditionMaxSamples
  /// centres; above that the SVD would cost more than the training itself (minutes and
  /// two more m x m matrices at 10,000), so it is condition_estimate and
  /// condition_exact is false.
  double condition_number = 0.0;
  bool condition_exact = true;
  /// 1-norm condition estimate of A (Hager's estimator, LAPACK's dlacon, through the
  /// Cholesky factor of the kernel): what the singularity check uses, because it costs
  /// a few solves where the SVD costs O(m^3). Within a factor m of condition_number.
  double condition_estimate = 0.0;
  double max_training_error = 0.0;  ///< max |s(x_i) - f_i| after the solve, target units
  double seconds = 0.0;             ///< wall time of the training
};

/// Above this condition estimate the system counts as numerically singular:
/// the solve would lose all but ~3 of double's 16 digits, so "exact interpolation"
/// would no longer mean anything.
inline constexpr double kMaxRbfConditionNumber = 1e13;

/// Up to this many centres TrainReport::condition_number is the exact 2-norm (an SVD).
inline constexpr Eigen::Index kExactConditionMaxSamples = 2000;

/// How a training runs: threads and the progress/cancel callback (training_progress.h).
struct RbfSolveOptions {
  int threads = 0;            ///< 0 = every hardware thread; 1 = the calling thread only
  TrainingCallback progress;  ///< may be empty; returning false throws TrainingCancelled
};

class RbfNetwork {
 public:
  RbfNetwork() = default;
  /// inputs: m x n (one training input per row), targets: m x n'. One shared sigma.
  /// DataError when m == 0, sizes disagree, any value is non-finite, sigma <= 0 or
  /// non-finite, two inputs coincide (naming the rows), or A is numerically singular
  /// (condition estimate above kMaxRbfConditionNumber, reported in the message).
  /// The exact 2-norm condition number (an SVD) is computed only when `report` is given.
  /// Solved as the symmetric kernel system Phi W = diag(D) F by an in-place Cholesky
  /// on `run.threads` threads (spd_solve.h): one m x m matrix of memory.
  static RbfNetwork train(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& targets,
                          double sigma, TrainReport* report = nullptr, const RbfSolveOptions& run = {});
  /// Rebuilds a trained network from stored parts (model files): centres m x n,
  /// sigmas m (one per centre, eq. 4's sigma_j), weights m x n'. DataError on
  /// mismatched shapes, m == 0, non-finite values or a sigma <= 0.
  static RbfNetwork from_parts(Eigen::MatrixXd centres, Eigen::VectorXd sigmas,
                               Eigen::MatrixXd weights);

  /// Normalized basis activations g_j(x), summing to 1 (m values). x has n values.
  Eigen::VectorXd basis(const Eigen::VectorXd& x) const;
  /// s(x) (n' values).
  Eigen::VectorXd evaluate(const Eigen::VectorXd& x) const;
  /// Allocation-free, thread-safe variant for the interactive loop: `x` has n entries,
  /// `out` n' entries (may not alias x). Bitwise the same result as evaluate().
  void evaluate_into(const double* x, double* out) const;

  /// max over rows i and columns of |s(points_i) - targets_i| (evaluated on `threads`).
  double max_error_at(const Eigen::MatrixXd& points, const Eigen::MatrixXd& targets, int threads = 1) const;

  const Eigen::MatrixXd& centres() const { return centres_; }  ///< m x n
  const Eigen::VectorXd& sigmas() const { return sigmas_; }    ///< m
  const Eigen::MatrixXd& weights() const { return weights_; }  ///< m x n'
  Eigen::Index input_size() const { return centres_.cols(); }
  Eigen::Index output_size() const { return weights_.cols(); }
  Eigen::Index centre_count() const { return centres_.rows(); }
  bool empty() const { return centres_.rows() == 0; }

 private:
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  void cache_layout();
  /// Smallest exponent |x - mu_j|^2 / (2 sigma_j^2) over the centres (the shift).
  double smallest_exponent(const double* x) const;

  Eigen::MatrixXd centres_;
  Eigen::VectorXd sigmas_;
  Eigen::MatrixXd weights_;
  Eigen::VectorXd inv_two_sigma_sq_;  // cached 1 / (2 sigma_j^2)
  RowMajor centre_rows_;              // row-major copies: one centre / weight row is contiguous
  RowMajor weight_rows_;
};

/// The singularity check's condition estimate of A for `inputs` at `sigma` (what
/// RbfNetwork::train compares with kMaxRbfConditionNumber; inf when the kernel is not
/// positive definite in double precision). For tables of sigmas that include singular ones.
double rbf_condition_estimate(const Eigen::MatrixXd& inputs, double sigma, int threads = 0);

/// Min and max Euclidean distance between distinct rows of `inputs` (0, 0 for m < 2).
std::pair<double, double> input_distance_range(const Eigen::MatrixXd& inputs);

/// The normalized Gaussian matrix G_ij = g_j(points_i) for centres (rows) with
/// per-centre sigmas: points k x n, centres m x n, sigmas m -> k x m, rows summing to 1.
/// With points == centres this is the paper's A.
Eigen::MatrixXd normalized_gaussian_matrix(const Eigen::MatrixXd& points,
                                           const Eigen::MatrixXd& centres,
                                           const Eigen::VectorXd& sigmas);

/// The un-normalized Gaussian kernel Phi_ij = exp(-|points_i - centres_j|^2 / (2 sigma^2)).
Eigen::MatrixXd gaussian_kernel_matrix(const Eigen::MatrixXd& points,
                                       const Eigen::MatrixXd& centres, double sigma);

/// 2-norm condition number sigma_max / sigma_min from the singular values (inf when
/// the matrix is exactly singular).
double condition_number_2norm(const Eigen::MatrixXd& a);

}  // namespace mien
