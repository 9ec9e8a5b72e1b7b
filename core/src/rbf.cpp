// The paper's normalized-Gaussian RBF network (eqs. 2-4). See rbf.h.
#include "mien/rbf.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "mien/error.h"
#include "mien/assert.h"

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

RbfNetwork RbfNetwork::train(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& targets,
                             double sigma, TrainReport* report) {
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

  RbfNetwork net;
  net.centres_ = inputs;
  net.sigmas_ = Eigen::VectorXd::Constant(inputs.rows(), sigma);
  const Eigen::MatrixXd a = normalized_gaussian_matrix(inputs, inputs, net.sigmas_);

  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
  const double rcond = lu.rcond();
  const double cond = rcond > 0.0 ? 1.0 / rcond : std::numeric_limits<double>::infinity();
  if (!(cond <= kMaxRbfConditionNumber)) {
    const auto [lo, hi] = input_distance_range(inputs);
    std::ostringstream s;
    s << "RBF system is numerically singular: condition number ~" << cond << " (limit "
      << kMaxRbfConditionNumber << ") with sigma " << sigma << " and " << inputs.rows()
      << " samples; try a smaller sigma (inputs are " << lo << " to " << hi << " apart)";
    throw DataError(s.str());
  }
  net.weights_ = lu.solve(targets);
  net.cache_layout();

  if (report) {
    const auto [lo, hi] = input_distance_range(inputs);
    report->sigma = sigma;
    report->min_input_distance = lo;
    report->max_input_distance = hi;
    report->condition_number = condition_number_2norm(a);
    report->condition_estimate = cond;
    report->max_training_error = (a * net.weights_ - targets).cwiseAbs().maxCoeff();
    report->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return net;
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
