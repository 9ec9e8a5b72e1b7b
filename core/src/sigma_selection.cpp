// Leave-one-out choice of sigma for the normalized-Gaussian network. See sigma_selection.h.
#include "mien/sigma_selection.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "mien/error.h"
#include "mien/rbf.h"
#include "training_monitor.h"

namespace mien {

Eigen::MatrixXd leave_one_out_residuals(const Eigen::MatrixXd& inputs,
                                        const Eigen::MatrixXd& targets, double sigma) {
  if (inputs.rows() < 2)
    throw DataError("leave-one-out needs at least 2 samples (got " + std::to_string(inputs.rows()) + ")");
  // Same validation as training (sizes, finiteness, sigma, duplicates, singularity).
  (void)RbfNetwork::train(inputs, targets, sigma);

  const Eigen::Index m = inputs.rows();
  // Derivation (Phi = un-normalized kernel, B = Phi^-1, D = row sums of Phi):
  //   retrained without i, the network solves for l != i
  //     sum_{j != i} Phi_lj w'_j / (D_l - Phi_li) = f_l,  i.e. Phi_{-i,-i} w' = y_{-i},
  //     with y_l = f_l (D_l - Phi_li),
  //   and predicts s'(x_i) = Phi_{i,-i} w' / (D_i - Phi_ii).
  //   Rippa: Phi_{i,-i} Phi_{-i,-i}^-1 y_{-i} = -(1/B_ii) sum_{l != i} B_il y_l.
  //   With W = B diag(D) F (the full network's weights, since A = diag(1/D) Phi) and
  //   M_il = B_il Phi_li (zero diagonal):
  //     sum_{l != i} B_il y_l = W_i - B_ii D_i f_i - (M F)_i.
  const Eigen::MatrixXd phi = gaussian_kernel_matrix(inputs, inputs, sigma);
  const Eigen::VectorXd d = phi.rowwise().sum();
  const Eigen::MatrixXd b = phi.partialPivLu().inverse();
  const Eigen::MatrixXd w = b * (d.asDiagonal() * targets);
  Eigen::MatrixXd coupling = b.cwiseProduct(phi.transpose());
  coupling.diagonal().setZero();
  const Eigen::MatrixXd coupled = coupling * targets;

  Eigen::MatrixXd residuals(m, targets.cols());
  for (Eigen::Index i = 0; i < m; ++i) {
    const double others = d(i) - phi(i, i);  // the denominator without centre i
    if (!(others > std::numeric_limits<double>::min() * 1e6)) {
      std::ostringstream s;
      s << "leave-one-out: sample " << i << " is too far from every other sample for sigma "
        << sigma << " (their basis functions vanish at its input)";
      throw DataError(s.str());
    }
    const Eigen::RowVectorXd sum_b_y = w.row(i) - b(i, i) * d(i) * targets.row(i) - coupled.row(i);
    const Eigen::RowVectorXd prediction = -sum_b_y / (b(i, i) * others);
    residuals.row(i) = targets.row(i) - prediction;
  }
  return residuals;
}

SigmaSearch choose_sigma_loo(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& targets,
                             int count, const RbfSolveOptions& run) {
  if (inputs.rows() < 3)
    throw DataError("automatic sigma needs at least 3 samples (got " + std::to_string(inputs.rows()) + ")");
  if (count < 2) count = 2;
  SigmaSearch search;
  const auto [lo, hi] = input_distance_range(inputs);
  search.min_input_distance = lo;
  search.max_input_distance = hi;
  // Duplicates, sizes and NaN are reported by training at the smallest sigma, which is
  // also the best-conditioned one.
  (void)RbfNetwork::train(inputs, targets, lo > 0.0 ? lo : 1.0);

  search.best_loo_rms = std::numeric_limits<double>::infinity();
  const double entries = static_cast<double>(targets.size());
  detail::TrainingMonitor monitor(run.progress);
  RbfSolveOptions quiet;
  quiet.threads = run.threads;
  for (int k = 0; k < count; ++k) {
    monitor.stage("sigma search " + std::to_string(k + 1) + "/" + std::to_string(count),
                  static_cast<double>(k) / count, static_cast<double>(k + 1) / count,
                  static_cast<std::size_t>(inputs.rows()));
    SigmaScore score;
    score.sigma = lo * std::pow(hi / lo, static_cast<double>(k) / (count - 1));
    score.loo_rms = std::numeric_limits<double>::infinity();
    try {
      TrainReport report;
      (void)RbfNetwork::train(inputs, targets, score.sigma, &report, quiet);
      score.condition_number = report.condition_number;
      score.condition_estimate = report.condition_estimate;
      score.loo_rms = std::sqrt(leave_one_out_residuals(inputs, targets, score.sigma).squaredNorm() / entries);
      score.usable = std::isfinite(score.loo_rms);
    } catch (const DataError&) {
      // Numerically singular at this sigma: keep the row, marked unusable, so the
      // table shows where the range ends.
      const Eigen::MatrixXd a =
          normalized_gaussian_matrix(inputs, inputs, Eigen::VectorXd::Constant(inputs.rows(), score.sigma));
      score.condition_number = condition_number_2norm(a);
      score.condition_estimate = rbf_condition_estimate(inputs, score.sigma);
    }
    // Ties (within rounding) go to the smaller, better-conditioned sigma. They happen:
    // on RBN2's layout the LOO error does not depend on sigma at all.
    if (score.usable && score.loo_rms < search.best_loo_rms * (1.0 - 1e-9)) {
      search.best_loo_rms = score.loo_rms;
      search.best_sigma = score.sigma;
    }
    search.table.push_back(score);
  }
  monitor.done();
  if (!(search.best_sigma > 0.0)) {
    std::ostringstream s;
    s << "automatic sigma: no sigma between " << lo << " and " << hi
      << " gives a usable RBF system (all numerically singular)";
    throw DataError(s.str());
  }
  return search;
}

}  // namespace mien
