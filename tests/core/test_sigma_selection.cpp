// Automatic sigma: leave-one-out residuals in closed form, and the sigma search.
#include <cmath>
#include <random>

#include "mien/error.h"
#include "mien/rbf.h"
#include "mien/sigma_selection.h"
#include "core/random_matrix.h"
#include "core/rbn1_layout.h"
#include "test_common.h"

namespace {

using mien::test::random_matrix;

Eigen::MatrixXd without_row(const Eigen::MatrixXd& m, Eigen::Index skip) {
  Eigen::MatrixXd out(m.rows() - 1, m.cols());
  for (Eigen::Index i = 0, r = 0; i < m.rows(); ++i)
    if (i != skip) out.row(r++) = m.row(i);
  return out;
}

/// The reference: retrain the network m times, each time without one sample.
Eigen::MatrixXd brute_force_loo(const Eigen::MatrixXd& x, const Eigen::MatrixXd& f, double sigma) {
  Eigen::MatrixXd r(f.rows(), f.cols());
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const auto net = mien::RbfNetwork::train(without_row(x, i), without_row(f, i), sigma);
    r.row(i) = f.row(i) - net.evaluate(x.row(i).transpose()).transpose();
  }
  return r;
}

using mien::test::rbn1_inputs;

}  // namespace

TEST_CASE("sigma: the closed-form LOO equals brute-force retraining to 1e-8") {
  const Eigen::MatrixXd x = random_matrix(15, 3, 1);
  const Eigen::MatrixXd f = random_matrix(15, 4, 2);
  for (double sigma : {0.3, 0.6, 1.0}) {
    CAPTURE(sigma);
    const Eigen::MatrixXd closed = mien::leave_one_out_residuals(x, f, sigma);
    const Eigen::MatrixXd brute = brute_force_loo(x, f, sigma);
    CHECK((closed - brute).cwiseAbs().maxCoeff() < 1e-8);
    CHECK(brute.cwiseAbs().maxCoeff() > 1e-3);  // the comparison is not between zeros
  }
}

TEST_CASE("sigma: on the RBN1 layout the closed form still matches retraining") {
  const Eigen::MatrixXd x = rbn1_inputs();
  Eigen::MatrixXd f = random_matrix(31, 6, 3);
  f.row(30).setZero();
  // sigma 0.3: cond ~1e4, so 1e-8 holds; at 0.5 (cond ~1e7) both sides lose digits
  // to the conditioning and agree to ~1e-6 relative to the residual size.
  const Eigen::MatrixXd closed = mien::leave_one_out_residuals(x, f, 0.3);
  const Eigen::MatrixXd brute = brute_force_loo(x, f, 0.3);
  CHECK((closed - brute).cwiseAbs().maxCoeff() < 1e-8);
  const Eigen::MatrixXd closed5 = mien::leave_one_out_residuals(x, f, 0.5);
  const Eigen::MatrixXd brute5 = brute_force_loo(x, f, 0.5);
  CHECK((closed5 - brute5).cwiseAbs().maxCoeff() < 1e-6 * brute5.cwiseAbs().maxCoeff());
}

TEST_CASE("sigma: Rippa's formula applied naively to the normalized A is a different LOO") {
  // c_i / (A^-1)_ii is exact for dropping row and column i of A, i.e. keeping every
  // basis function normalized over all m centres. Retraining renormalizes over m - 1,
  // so the naive formula does not predict what a retrained network does.
  const Eigen::MatrixXd x = random_matrix(10, 2, 4);
  const Eigen::MatrixXd f = random_matrix(10, 1, 5);
  const double sigma = 0.6;
  const Eigen::MatrixXd a = mien::normalized_gaussian_matrix(x, x, Eigen::VectorXd::Constant(10, sigma));
  const Eigen::MatrixXd a_inv = a.inverse();
  const Eigen::VectorXd c = a_inv * f;
  const Eigen::MatrixXd brute = brute_force_loo(x, f, sigma);
  double naive_vs_brute = 0.0;
  for (Eigen::Index i = 0; i < 10; ++i) {
    const double naive = c(i) / a_inv(i, i);
    // The same number from the block system itself: drop row and column i of A.
    const Eigen::MatrixXd a_minus = without_row(without_row(a, i).transpose(), i).transpose();
    const Eigen::VectorXd w_minus = a_minus.partialPivLu().solve(without_row(f, i));
    Eigen::RowVectorXd a_row(9);
    for (Eigen::Index j = 0, r = 0; j < 10; ++j)
      if (j != i) a_row(r++) = a(i, j);
    CHECK(naive == doctest::Approx(f(i, 0) - a_row.dot(w_minus)).epsilon(1e-9));
    naive_vs_brute = std::max(naive_vs_brute, std::abs(naive - brute(i, 0)));
  }
  CHECK(naive_vs_brute > 1e-3);
}

TEST_CASE("sigma: the search spans the input distances and picks the table's minimum") {
  const Eigen::MatrixXd x = rbn1_inputs();
  // Smooth targets along each axis: a quadratic degree curve per emotion.
  Eigen::MatrixXd f(31, 2);
  for (Eigen::Index i = 0; i < 31; ++i) {
    const double t = x.row(i).sum();
    f(i, 0) = t * t;
    f(i, 1) = x(i, 0) - x(i, 1);
  }
  const mien::SigmaSearch s = mien::choose_sigma_loo(x, f, 13);
  REQUIRE(s.table.size() == 13);
  CHECK(s.table.front().sigma == doctest::Approx(0.1).epsilon(1e-12));
  CHECK(s.table.back().sigma == doctest::Approx(std::sqrt(2.0)).epsilon(1e-12));
  CHECK(s.min_input_distance == doctest::Approx(0.1).epsilon(1e-12));
  double best = 1e300;
  for (std::size_t k = 0; k < s.table.size(); ++k) {
    if (k > 0) CHECK(s.table[k].sigma > s.table[k - 1].sigma);
    if (s.table[k].usable) best = std::min(best, s.table[k].loo_rms);
  }
  CHECK(s.best_loo_rms == best);
  CHECK(s.table.front().usable);
  // Wider Gaussians look more alike: the condition number grows with sigma, and rows
  // past the singularity limit stay in the table marked unusable.
  for (std::size_t k = 0; k < s.table.size(); ++k) {
    CAPTURE(s.table[k].sigma);
    if (k > 0) CHECK(s.table[k].condition_number > s.table[k - 1].condition_number);
    CHECK(s.table[k].usable == (s.table[k].condition_estimate <= mien::kMaxRbfConditionNumber));
    // The 1-norm estimate and the 2-norm condition agree within a factor m.
    CHECK(s.table[k].condition_estimate <= 31.0 * 2.0 * s.table[k].condition_number);
    CHECK(s.table[k].condition_number <= 31.0 * 2.0 * s.table[k].condition_estimate);
    if (!s.table[k].usable) CHECK(std::isinf(s.table[k].loo_rms));
  }
}

TEST_CASE("sigma: error paths") {
  CHECK_THROWS_AS(mien::choose_sigma_loo(random_matrix(2, 2, 6), random_matrix(2, 1, 7)), mien::DataError);
  Eigen::MatrixXd dup = random_matrix(5, 2, 8);
  dup.row(4) = dup.row(0);
  CHECK_THROWS_WITH_AS(mien::choose_sigma_loo(dup, random_matrix(5, 1, 9)),
                       doctest::Contains("inputs 0 and 4 coincide"), mien::DataError);
  CHECK_THROWS_AS(mien::leave_one_out_residuals(random_matrix(5, 2, 10), random_matrix(5, 1, 11), -1.0),
                  mien::DataError);
}

TEST_CASE("sigma: on RBN2's layout the LOO error does not depend on sigma") {
  // Six unit vectors and the origin. Left out, an emotion e_k sees the five others at
  // distance sqrt(2) and the origin at 1; its kernel row [a^2 x5, a] (a = e^(-1/2s^2))
  // is exactly a times the origin's row [a x5, 1], and so is its normalizer, so the
  // retrained network predicts at e_k what it has at the origin: the neutral, 0. Left
  // out, the origin is predicted by symmetry as the mean of the six. No sigma is better.
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(7, 6);
  for (int e = 0; e < 6; ++e) x(e, e) = 1.0;
  Eigen::MatrixXd f = random_matrix(7, 5, 12);
  f.row(6).setZero();
  for (double sigma : {0.7, 1.0, 1.3}) {
    CAPTURE(sigma);
    const Eigen::MatrixXd r = mien::leave_one_out_residuals(x, f, sigma);
    CHECK((r.topRows(6) - f.topRows(6)).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((r.row(6) + f.topRows(6).colwise().mean()).cwiseAbs().maxCoeff() < 1e-12);
  }
  const mien::SigmaSearch s = mien::choose_sigma_loo(x, f, 9);
  CHECK(s.best_sigma == s.table.front().sigma);  // a tie goes to the best-conditioned sigma
}
