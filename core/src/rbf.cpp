// The paper's normalized-Gaussian RBF network (eqs. 2-4). See rbf.h.
#include "mien/rbf.h"

#include <algorithm>
#include <atomic>
#include <vector>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "mien/error.h"
#include "mien/assert.h"
#include "spd_solve.h"
#include "training_monitor.h"

namespace mien {
namespace {

// Two inputs closer than this are "the same input": emotion vectors are O(1) values,
// so 1e-9 is far below any meaningful spacing and far above rounding noise.
constexpr double kCoincidentDistance = 1e-9;

std::string shape_text(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + " x " + std::to_string(m.cols());
}

void require_finite(const Eigen::MatrixXd& m, const char* what) {
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      if (!std::isfinite(m(i, j))) {
        std::ostringstream s;
        s << "RBF " << what << " row " << i << " column " << j << " is not finite (" << m(i, j) << ")";
        throw DataError(s.str());
      }
}

void require_distinct_rows(const Eigen::MatrixXd& inputs) {
  for (Eigen::Index i = 0; i < inputs.rows(); ++i)
    for (Eigen::Index j = i + 1; j < inputs.rows(); ++j) {
      const double d = (inputs.row(i) - inputs.row(j)).norm();
      if (d < kCoincidentDistance) {
        std::ostringstream s;
        s << "RBF training inputs " << i << " and " << j << " coincide (distance " << d
          << "): an interpolating network cannot give two outputs for one input";
        throw DataError(s.str());
      }
    }
}

}  // namespace

std::pair<double, double> input_distance_range(const Eigen::MatrixXd& inputs) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = 0.0;
  for (Eigen::Index i = 0; i < inputs.rows(); ++i)
    for (Eigen::Index j = i + 1; j < inputs.rows(); ++j) {
      const double d = (inputs.row(i) - inputs.row(j)).norm();
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
  if (inputs.rows() < 2) lo = 0.0;
  return {lo, hi};
}

Eigen::MatrixXd gaussian_kernel_matrix(const Eigen::MatrixXd& points,
                                       const Eigen::MatrixXd& centres, double sigma) {
  Eigen::MatrixXd phi(points.rows(), centres.rows());
  const double k = 1.0 / (2.0 * sigma * sigma);
  for (Eigen::Index i = 0; i < points.rows(); ++i)
    for (Eigen::Index j = 0; j < centres.rows(); ++j)
      phi(i, j) = std::exp(-(points.row(i) - centres.row(j)).squaredNorm() * k);
  return phi;
}

Eigen::MatrixXd normalized_gaussian_matrix(const Eigen::MatrixXd& points,
                                           const Eigen::MatrixXd& centres,
                                           const Eigen::VectorXd& sigmas) {
  Eigen::MatrixXd g(points.rows(), centres.rows());
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    double smallest = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < centres.rows(); ++j) {
      g(i, j) = (points.row(i) - centres.row(j)).squaredNorm() / (2.0 * sigmas(j) * sigmas(j));
      smallest = std::min(smallest, g(i, j));
    }
    // The shift cancels in the quotient of eq. 4 and keeps at least one term at exp(0).
    for (Eigen::Index j = 0; j < centres.rows(); ++j) g(i, j) = std::exp(smallest - g(i, j));
    g.row(i) /= g.row(i).sum();
  }
  return g;
}

double condition_number_2norm(const Eigen::MatrixXd& a) {
  const Eigen::VectorXd s = Eigen::BDCSVD<Eigen::MatrixXd>(a).singularValues();
  if (s.size() == 0) return 0.0;
  const double smallest = s(s.size() - 1);
  if (!(smallest > 0.0)) return std::numeric_limits<double>::infinity();
  return s(0) / smallest;
}

namespace {

/// The kernel system of a training, factored: Phi = L L^T in place, D = row sums of Phi.
struct FactoredKernel {
  Eigen::MatrixXd factor;  // L in the lower triangle
  Eigen::VectorXd row_sums;
  double a_norm1 = 0.0;    // ||A||_1 = max_j sum_i Phi_ij / D_i
  bool positive = false;   // false: not positive definite in double precision
};

/// Phi_ij = exp(-|x_i - x_j|^2 / (2 sigma^2)) for the lower triangle, by row blocks on
/// several threads; the monitor hears after each block.
Eigen::MatrixXd kernel_lower(const Eigen::MatrixXd& inputs, double sigma, int threads,
                             detail::TrainingMonitor& monitor) {
  const Eigen::Index m = inputs.rows();
  Eigen::MatrixXd phi(m, m);
  const double k = 1.0 / (2.0 * sigma * sigma);
  const Eigen::MatrixXd x = inputs.transpose();  // one input per column: contiguous
  constexpr Eigen::Index kRows = 512;
  for (Eigen::Index r = 0; r < m; r += kRows) {
    const Eigen::Index r1 = std::min(m, r + kRows);
    // Columns of the lower triangle: column j holds rows j..m-1 (contiguous in memory).
    detail::parallel_for(r1 - r, threads, [&](Eigen::Index c0, Eigen::Index c1) {
      for (Eigen::Index j = r + c0; j < r + c1; ++j) {
        phi(j, j) = 1.0;
        for (Eigen::Index i = j + 1; i < m; ++i) phi(i, j) = std::exp(-(x.col(i) - x.col(j)).squaredNorm() * k);
      }
    });
    monitor.report(1.0 - std::pow(static_cast<double>(m - r1) / static_cast<double>(m), 2.0));
  }
  return phi;
}

/// Builds and factors the kernel system of `inputs` at `sigma` (the stages "kernel
/// matrix" and "factorization" of the monitor, within [begin, end]).
FactoredKernel factor_kernel(const Eigen::MatrixXd& inputs, double sigma, int threads,
                             detail::TrainingMonitor& monitor, double begin, double end,
                             Eigen::MatrixXd* normalized_copy) {
  const Eigen::Index m = inputs.rows();
  const double md = static_cast<double>(m);
  const double m3 = md * md * md / 3.0, m2 = md * md * 4.0;
  const double split = begin + (end - begin) * m2 / (m2 + m3);  // exp() per entry ~ 8 flops
  FactoredKernel out;
  monitor.stage("kernel matrix", begin, split, static_cast<std::size_t>(m));
  out.factor = kernel_lower(inputs, sigma, threads, monitor);
  Eigen::MatrixXd& phi = out.factor;
  out.row_sums = Eigen::VectorXd::Zero(m);
  for (Eigen::Index j = 0; j < m; ++j) {  // symmetric: row sums from the lower triangle
    out.row_sums(j) += phi(j, j);
    for (Eigen::Index i = j + 1; i < m; ++i) {
      out.row_sums(i) += phi(i, j);
      out.row_sums(j) += phi(i, j);
    }
  }
  Eigen::VectorXd column_norms = Eigen::VectorXd::Zero(m);  // of A = diag(1/D) Phi
  for (Eigen::Index j = 0; j < m; ++j) {
    column_norms(j) += phi(j, j) / out.row_sums(j);
    for (Eigen::Index i = j + 1; i < m; ++i) {
      column_norms(j) += phi(i, j) / out.row_sums(i);
      column_norms(i) += phi(i, j) / out.row_sums(j);
    }
  }
  out.a_norm1 = column_norms.maxCoeff();
  if (normalized_copy) {
    *normalized_copy = phi.selfadjointView<Eigen::Lower>();
    *normalized_copy = out.row_sums.cwiseInverse().asDiagonal() * *normalized_copy;
  }
  monitor.stage("factorization", split, end);
  out.positive = detail::cholesky_in_place(phi, threads, [&](double f) { monitor.report(f); });
  return out;
}

/// cond_1(A) estimate from the factored kernel: A^-1 = Phi^-1 D, A^-T = D Phi^-1.
double condition_estimate(const FactoredKernel& k) {
  if (!k.positive) return std::numeric_limits<double>::infinity();
  const Eigen::MatrixXd& l = k.factor;
  auto phi_solve = [&](Eigen::VectorXd& v) {
    l.triangularView<Eigen::Lower>().solveInPlace(v);
    l.triangularView<Eigen::Lower>().adjoint().solveInPlace(v);
  };
  const double inverse = detail::estimate_inverse_norm1(
      l.rows(),
      [&](Eigen::VectorXd& v) {
        v = v.cwiseProduct(k.row_sums);
        phi_solve(v);
      },
      [&](Eigen::VectorXd& v) {
        phi_solve(v);
        v = v.cwiseProduct(k.row_sums);
      });
  const double c = k.a_norm1 * inverse;
  return std::isfinite(c) ? c : std::numeric_limits<double>::infinity();
}

}  // namespace

double rbf_condition_estimate(const Eigen::MatrixXd& inputs, double sigma, int threads) {
  const TrainingCallback none;
  detail::TrainingMonitor monitor(none);
  return condition_estimate(factor_kernel(inputs, sigma, detail::resolve_threads(threads), monitor, 0.0, 1.0, nullptr));
}

RbfNetwork RbfNetwork::train(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& targets,
                             double sigma, TrainReport* report, const RbfSolveOptions& run) {
  const auto start = std::chrono::steady_clock::now();
  if (inputs.rows() == 0) throw DataError("RBF training needs at least one sample (got 0)");
  if (targets.rows() != inputs.rows())
    throw DataError("RBF training: " + std::to_string(inputs.rows()) + " inputs but " +
                    std::to_string(targets.rows()) + " targets (inputs " + shape_text(inputs) +
                    ", targets " + shape_text(targets) + ")");
  if (inputs.cols() == 0 || targets.cols() == 0)
    throw DataError("RBF training: empty input or output dimension (inputs " + shape_text(inputs) +
                    ", targets " + shape_text(targets) + ")");
  if (!std::isfinite(sigma) || sigma <= 0.0) {
    std::ostringstream s;
    s << "RBF sigma must be a finite number > 0 (got " << sigma << ")";
    throw DataError(s.str());
  }
  require_finite(inputs, "input");
  require_finite(targets, "target");
  require_distinct_rows(inputs);

  const int threads = detail::resolve_threads(run.threads);
  detail::TrainingMonitor monitor(run.progress);
  const Eigen::Index m = inputs.rows();
  RbfNetwork net;
  net.centres_ = inputs;
  net.sigmas_ = Eigen::VectorXd::Constant(m, sigma);

  // The exact 2-norm condition needs A itself (an SVD), so small systems keep a copy.
  Eigen::MatrixXd a;
  const bool exact = report && m <= kExactConditionMaxSamples;
  FactoredKernel kernel = factor_kernel(inputs, sigma, threads, monitor, 0.0, 0.9, exact ? &a : nullptr);
  monitor.stage("solve", 0.9, 0.95);
  const double cond = condition_estimate(kernel);
  if (!(cond <= kMaxRbfConditionNumber)) {
    const auto [lo, hi] = input_distance_range(inputs);
    std::ostringstream s;
    s << "RBF system is numerically singular: condition number ~" << cond << " (limit "
      << kMaxRbfConditionNumber << ") with sigma " << sigma << " and " << m
      << " samples; try a smaller sigma (inputs are " << lo << " to " << hi << " apart)";
    throw DataError(s.str());
  }
  // A W = F  <=>  Phi W = diag(D) F.
  net.weights_ = kernel.row_sums.asDiagonal() * targets;
  detail::cholesky_solve_in_place(kernel.factor, net.weights_, threads);
  kernel = FactoredKernel{};  // the m x m matrix is not needed any more
  net.cache_layout();

  if (report) {
    monitor.stage("training error", 0.95, 1.0);
    const auto [lo, hi] = input_distance_range(inputs);
    report->sigma = sigma;
    report->min_input_distance = lo;
    report->max_input_distance = hi;
    report->condition_exact = exact;
    report->condition_number = exact ? condition_number_2norm(a) : cond;
    report->condition_estimate = cond;
    // max |A W - F| without A: s(x_i) is row i of A W.
    report->max_training_error = net.max_error_at(inputs, targets, threads);
    report->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  monitor.done();
  return net;
}

double RbfNetwork::max_error_at(const Eigen::MatrixXd& points, const Eigen::MatrixXd& targets, int threads) const {
  const Eigen::Index rows = points.rows();
  std::vector<double> worst(static_cast<std::size_t>(std::max(1, threads)), 0.0);
  std::atomic<int> slot{0};
  detail::parallel_for(rows, threads, [&](Eigen::Index r0, Eigen::Index r1) {
    const int mine = slot++;
    Eigen::VectorXd x(points.cols()), out(output_size());
    double w = 0.0;
    for (Eigen::Index i = r0; i < r1; ++i) {
      x = points.row(i).transpose();
      evaluate_into(x.data(), out.data());
      w = std::max(w, (out - targets.row(i).transpose()).cwiseAbs().maxCoeff());
    }
    worst[static_cast<std::size_t>(mine)] = w;
  });
  return *std::max_element(worst.begin(), worst.end());
}

RbfNetwork RbfNetwork::from_parts(Eigen::MatrixXd centres, Eigen::VectorXd sigmas,
                                  Eigen::MatrixXd weights) {
  if (centres.rows() == 0) throw DataError("RBF network needs at least one centre (got 0)");
  if (sigmas.size() != centres.rows() || weights.rows() != centres.rows())
    throw DataError("RBF parts disagree: centres " + shape_text(centres) + ", " +
                    std::to_string(sigmas.size()) + " sigmas, weights " + shape_text(weights) +
                    " (need one sigma and one weight row per centre)");
  if (centres.cols() == 0 || weights.cols() == 0)
    throw DataError("RBF parts: empty input or output dimension (centres " + shape_text(centres) +
                    ", weights " + shape_text(weights) + ")");
  require_finite(centres, "centre");
  require_finite(weights, "weight");
  for (Eigen::Index j = 0; j < sigmas.size(); ++j)
    if (!std::isfinite(sigmas(j)) || sigmas(j) <= 0.0) {
      std::ostringstream s;
      s << "RBF sigma of centre " << j << " must be a finite number > 0 (got " << sigmas(j) << ")";
      throw DataError(s.str());
    }
  RbfNetwork net;
  net.centres_ = std::move(centres);
  net.sigmas_ = std::move(sigmas);
  net.weights_ = std::move(weights);
  net.cache_layout();
  return net;
}

void RbfNetwork::cache_layout() {
  inv_two_sigma_sq_ = (2.0 * sigmas_.array().square()).inverse().matrix();
  centre_rows_ = centres_;
  weight_rows_ = weights_;
}

double RbfNetwork::smallest_exponent(const double* x) const {
  const Eigen::Index n = centres_.cols();
  double smallest = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < centres_.rows(); ++j) {
    const double* mu = centre_rows_.data() + j * n;
    double d2 = 0.0;
    for (Eigen::Index k = 0; k < n; ++k) d2 += (x[k] - mu[k]) * (x[k] - mu[k]);
    smallest = std::min(smallest, d2 * inv_two_sigma_sq_(j));
  }
  return smallest;
}

void RbfNetwork::evaluate_into(const double* x, double* out) const {
  // Two passes over the centres instead of a scratch buffer: the first finds the
  // log-sum-exp shift, the second accumulates sum_j e_j w_j and sum_j e_j. No
  // allocation, no mutable state, so the app may call it from any thread.
  const Eigen::Index n = centres_.cols();
  const Eigen::Index outputs = weights_.cols();
  const double shift = smallest_exponent(x);
  Eigen::Map<Eigen::VectorXd> sum(out, outputs);
  sum.setZero();
  double total = 0.0;
  for (Eigen::Index j = 0; j < centres_.rows(); ++j) {
    const double* mu = centre_rows_.data() + j * n;
    double d2 = 0.0;
    for (Eigen::Index k = 0; k < n; ++k) d2 += (x[k] - mu[k]) * (x[k] - mu[k]);
    const double e = std::exp(shift - d2 * inv_two_sigma_sq_(j));
    total += e;
    sum.noalias() += e * weight_rows_.row(j).transpose();  // contiguous row: vectorized
  }
  sum *= 1.0 / total;
}

Eigen::VectorXd RbfNetwork::basis(const Eigen::VectorXd& x) const {
  MIEN_ASSERT_EQ(x.size(), input_size(), "RbfNetwork::basis: input size");
  return normalized_gaussian_matrix(x.transpose(), centres_, sigmas_).row(0).transpose();
}

Eigen::VectorXd RbfNetwork::evaluate(const Eigen::VectorXd& x) const {
  MIEN_ASSERT_EQ(x.size(), input_size(), "RbfNetwork::evaluate: input size");
  Eigen::VectorXd out(output_size());
  evaluate_into(x.data(), out.data());
  return out;
}

}  // namespace mien
