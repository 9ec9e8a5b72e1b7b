#pragma once
// Choosing the RBF width sigma automatically: leave-one-out cross-validation in closed
// form (Rippa 1999), over the paper's range between the smallest and the largest
// distance of the training inputs.
//
// Rippa's identity: for ANY invertible interpolation matrix K (symmetric or not) and
// coefficients c = K^-1 y, the interpolant built without row and column i misses y_i
// by exactly c_i / (K^-1)_ii. Applied naively to the paper's normalized matrix A it
// would describe a network whose basis is still normalized over all m centres, which
// is not what retraining on m - 1 samples gives: removing a centre changes every
// other basis function's denominator. So we apply the identity to the un-normalized
// Gaussian kernel Phi (A = diag(1/D) Phi, D_l = sum_j Phi_lj) and carry the changed
// denominator D_l - Phi_li along. The result equals brute-force retraining (tested to
// 1e-8) at the cost of one m x m inverse per sigma.

#include <vector>

#include <Eigen/Dense>

#include "mien/rbf.h"

namespace mien {

/// Leave-one-out residuals of the normalized-Gaussian network with one shared sigma:
/// row i = f_i - s^(-i)(x_i), where s^(-i) is the network retrained without sample i.
/// inputs m x n, targets m x n', m >= 2. DataError for the same reasons as
/// RbfNetwork::train, or when a sample is so far from all others (for this sigma)
/// that its neighbours' basis functions underflow at its input.
Eigen::MatrixXd leave_one_out_residuals(const Eigen::MatrixXd& inputs,
                                        const Eigen::MatrixXd& targets, double sigma);

struct SigmaScore {
  double sigma = 0.0;
  double loo_rms = 0.0;           ///< RMS of all LOO residual entries (target units); inf if unusable
  double condition_number = 0.0;  ///< 2-norm, of the full system A at this sigma
  double condition_estimate = 0.0;  ///< LU 1-norm estimate (decides `usable`)
  bool usable = false;            ///< false when the system is numerically singular
};

struct SigmaSearch {
  std::vector<SigmaScore> table;  ///< ascending sigma
  double best_sigma = 0.0;        ///< smallest loo_rms among usable rows
  double best_loo_rms = 0.0;
  double min_input_distance = 0.0;
  double max_input_distance = 0.0;
};

/// Scores `count` sigmas spaced geometrically from the smallest to the largest input
/// distance (both included) and picks the one with the smallest LOO RMS. DataError
/// when m < 3 (leaving one out must leave a network to test), inputs coincide, or no
/// sigma in the range gives a usable system. `run.progress` hears once per sigma
/// (stage "sigma search k/count") and may cancel between sigmas (TrainingCancelled).
/// The LOO formula needs a full m x m inverse per sigma: meant for hundreds of
/// samples, not tens of thousands (choose a sigma by hand there).
SigmaSearch choose_sigma_loo(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& targets,
                             int count = 25, const RbfSolveOptions& run = {});

}  // namespace mien
