// The paper's normalized-Gaussian RBF network (eqs. 2-4).
#include <cmath>
#include <limits>
#include <random>

#include "mien/error.h"
#include "mien/rbf.h"
#include "core/random_matrix.h"
#include "core/rbn1_layout.h"
#include "test_common.h"

namespace {

using mien::test::random_matrix;

using mien::DataError;
using mien::RbfNetwork;
using mien::TrainReport;

using mien::test::rbn1_inputs;

}  // namespace

TEST_CASE("rbf: a two-centre network matches the hand computation") {
  // Centres x1 = 0, x2 = 1 (one input), sigma = 1, targets f1 = 1, f2 = 3.
  // Un-normalized: exp(-0/2) = 1 and a = exp(-1/2). Each row of A is normalized:
  //   p = 1 / (1 + a) = 0.622459331201854564...,  q = a / (1 + a) = 1 - p = 0.377540668798145435...
  //   A = [[p, q], [q, p]]   (symmetric here because both sigmas are equal)
  // A W = F with det = p^2 - q^2 = (p - q)(p + q) = 2p - 1:
  //   w1 = (p - 3q) / (2p - 1) = (4p - 3) / (2p - 1) = -2.082988165073596568...
  //   w2 = (3p - q) / (2p - 1) = (4p - 1) / (2p - 1) =  6.082988165073596568...
  // At the midpoint x = 0.5 both Gaussians are equal, g = (1/2, 1/2):
  //   s(0.5) = (w1 + w2) / 2 = (8p - 4) / (2 (2p - 1)) = 2   exactly, the mean of 1 and 3.
  // At x = 2 (outside the centres): g1 = e^-2 / (e^-2 + e^-1/2) = 1 / (1 + e^1.5)
  //   = 0.182425523806356340..., g2 = 0.817574476193643659...
  //   s(2) = g1 w1 + g2 w2 = 4.593305655656187404...  (bc -l, 30 digits)
  Eigen::MatrixXd x(2, 1);
  x << 0.0, 1.0;
  Eigen::MatrixXd f(2, 1);
  f << 1.0, 3.0;
  TrainReport report;
  const RbfNetwork net = RbfNetwork::train(x, f, 1.0, &report);

  const Eigen::MatrixXd a = mien::normalized_gaussian_matrix(x, x, net.sigmas());
  CHECK(a(0, 0) == doctest::Approx(0.622459331201854564).epsilon(1e-15));
  CHECK(a(0, 1) == doctest::Approx(0.377540668798145435).epsilon(1e-15));
  CHECK(a(1, 0) == doctest::Approx(0.377540668798145435).epsilon(1e-15));
  CHECK(a(1, 1) == doctest::Approx(0.622459331201854564).epsilon(1e-15));
  CHECK(net.weights()(0, 0) == doctest::Approx(-2.082988165073596568).epsilon(1e-14));
  CHECK(net.weights()(1, 0) == doctest::Approx(6.082988165073596568).epsilon(1e-14));

  CHECK(net.evaluate(Eigen::VectorXd::Constant(1, 0.5))(0) == doctest::Approx(2.0).epsilon(1e-15));
  CHECK(net.evaluate(Eigen::VectorXd::Constant(1, 2.0))(0) == doctest::Approx(4.593305655656187404).epsilon(1e-14));
  const Eigen::VectorXd g = net.basis(Eigen::VectorXd::Constant(1, 2.0));
  CHECK(g(0) == doctest::Approx(0.182425523806356340).epsilon(1e-15));
  CHECK(g(1) == doctest::Approx(0.817574476193643659).epsilon(1e-15));

  // Report: one distance (1), cond of [[p,q],[q,p]] = (p+q)/(p-q) = 1/(2p-1) = 4.0830...
  CHECK(report.sigma == 1.0);
  CHECK(report.min_input_distance == 1.0);
  CHECK(report.max_input_distance == 1.0);
  CHECK(report.condition_number == doctest::Approx(1.0 / (2 * 0.622459331201854564 - 1)).epsilon(1e-12));
  CHECK(report.max_training_error < 1e-15);
}

TEST_CASE("rbf: reproduces every training sample of a well-conditioned random set to 1e-9") {
  const Eigen::MatrixXd x = random_matrix(31, 6, 7);
  const Eigen::MatrixXd f = 3.0 * random_matrix(31, 60, 8);
  TrainReport report;
  const RbfNetwork net = RbfNetwork::train(x, f, 0.5, &report);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    worst = std::max(worst, (net.evaluate(x.row(i).transpose()) - f.row(i).transpose()).cwiseAbs().maxCoeff());
  CHECK(worst < 1e-9);
  CHECK(report.max_training_error < 1e-9);
  CHECK(report.condition_number < 1e3);  // random 6-D inputs are well apart at sigma 0.5
}

TEST_CASE("rbf: on the paper's RBN1 layout (sigma 0.5) training samples come back to what cond allows") {
  // Degrees 0.1 apart with sigma 0.5 make neighbouring Gaussians nearly equal
  // (exp(-0.01/0.5) = 0.98): A is ill-conditioned, cond ~1.9e7. Weights stored in
  // double reproduce samples only to about eps * cond * |F|, whatever the solver, so
  // for arbitrary (random) targets the stated tolerance is 1e-15 * cond * max|F|
  // (~6e-8 here; measured 3.8e-9). Targets that vary smoothly along each degree axis,
  // as real expression degrees do, hardly excite the small singular vectors and come
  // back to 1e-9.
  const Eigen::MatrixXd x = rbn1_inputs();
  Eigen::MatrixXd f = 3.0 * random_matrix(31, 60, 9);
  f.row(30).setZero();  // neutral
  TrainReport report;
  const RbfNetwork net = RbfNetwork::train(x, f, 0.5, &report);
  MESSAGE("RBN1 layout, sigma 0.5: cond(A) = " << report.condition_number
          << ", max training error = " << report.max_training_error);
  CHECK(report.condition_number > 1e3);
  CHECK(report.condition_number < mien::kMaxRbfConditionNumber);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    worst = std::max(worst, (net.evaluate(x.row(i).transpose()) - f.row(i).transpose()).cwiseAbs().maxCoeff());
  CHECK(worst <= 1e-15 * report.condition_number * f.cwiseAbs().maxCoeff());

  Eigen::MatrixXd smooth(31, 60);  // per coordinate: a cubic degree curve per emotion
  const Eigen::MatrixXd c = 3.0 * random_matrix(60, 18, 23);
  for (Eigen::Index i = 0; i < 31; ++i)
    for (Eigen::Index k = 0; k < 60; ++k) {
      double v = 0.0;
      for (Eigen::Index e = 0; e < 6; ++e) {
        const double d = x(i, e);
        v += c(k, 3 * e) * d + c(k, 3 * e + 1) * d * d + c(k, 3 * e + 2) * d * d * d;
      }
      smooth(i, k) = v;
    }
  TrainReport smooth_report;
  const RbfNetwork smooth_net = RbfNetwork::train(x, smooth, 0.5, &smooth_report);
  double smooth_worst = 0.0;
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    smooth_worst = std::max(smooth_worst, (smooth_net.evaluate(x.row(i).transpose()) - smooth.row(i).transpose()).cwiseAbs().maxCoeff());
  MESSAGE("smooth degree curves: max training error = " << smooth_worst);
  CHECK(smooth_worst < 1e-9);
  CHECK(report.min_input_distance == doctest::Approx(0.1).epsilon(1e-12));
  CHECK(report.max_input_distance == doctest::Approx(std::sqrt(2.0)).epsilon(1e-12));
}

TEST_CASE("rbf: the normalized basis sums to 1 everywhere, also far from every centre") {
  const Eigen::MatrixXd x = rbn1_inputs();
  const RbfNetwork net = RbfNetwork::train(x, random_matrix(31, 4, 10), 0.5);
  const Eigen::MatrixXd probes = 2.0 * random_matrix(50, 6, 11);
  for (Eigen::Index i = 0; i < probes.rows(); ++i) {
    const Eigen::VectorXd g = net.basis(probes.row(i).transpose());
    CHECK(g.sum() == doctest::Approx(1.0).epsilon(1e-14));
    CHECK(g.minCoeff() >= 0.0);
  }
  // 100 units away exp(-d^2 / 2 sigma^2) underflows to 0 for every centre; the
  // log-sum-exp shift keeps the quotient defined: it picks the nearest centre.
  Eigen::VectorXd far = Eigen::VectorXd::Zero(6);
  far(2) = 100.0;  // nearest centre: angry at degree 1.0, row 10
  const Eigen::VectorXd g = net.basis(far);
  CHECK(g.sum() == doctest::Approx(1.0).epsilon(1e-14));
  CHECK(g(10) == doctest::Approx(1.0).epsilon(1e-12));
  const Eigen::VectorXd s = net.evaluate(far);
  CHECK(s.allFinite());
  CHECK((s - net.weights().row(10).transpose()).cwiseAbs().maxCoeff() < 1e-9 * net.weights().cwiseAbs().maxCoeff());
}

TEST_CASE("rbf: evaluate_into equals evaluate and basis . W") {
  const Eigen::MatrixXd x = random_matrix(12, 3, 12);
  const RbfNetwork net = RbfNetwork::train(x, random_matrix(12, 5, 13), 0.7);
  const Eigen::VectorXd probe = Eigen::Vector3d(0.1, -0.3, 0.25);
  double out[5];
  net.evaluate_into(probe.data(), out);
  const Eigen::VectorXd s = net.evaluate(probe);
  const Eigen::VectorXd via_basis = net.weights().transpose() * net.basis(probe);
  for (int k = 0; k < 5; ++k) {
    CHECK(out[k] == s(k));  // bitwise: evaluate() calls evaluate_into
    CHECK(out[k] == doctest::Approx(via_basis(k)).epsilon(1e-13));
  }
}

TEST_CASE("rbf: from_parts rebuilds the same network") {
  const Eigen::MatrixXd x = random_matrix(8, 2, 14);
  const RbfNetwork net = RbfNetwork::train(x, random_matrix(8, 3, 15), 0.6);
  const RbfNetwork copy = RbfNetwork::from_parts(net.centres(), net.sigmas(), net.weights());
  const Eigen::VectorXd probe = Eigen::Vector2d(0.2, 0.4);
  CHECK((copy.evaluate(probe) - net.evaluate(probe)).norm() == 0.0);
}

TEST_CASE("rbf: input distance range") {
  Eigen::MatrixXd x(3, 2);
  x << 0, 0, 3, 4, 0, 1;
  const auto [lo, hi] = mien::input_distance_range(x);
  CHECK(lo == 1.0);
  CHECK(hi == 5.0);
}

TEST_CASE("rbf: bad training data are DataErrors that say what is wrong") {
  const Eigen::MatrixXd x = random_matrix(4, 2, 16);
  const Eigen::MatrixXd f = random_matrix(4, 3, 17);
  CHECK_THROWS_WITH_AS(RbfNetwork::train(Eigen::MatrixXd(0, 2), Eigen::MatrixXd(0, 3), 1.0),
                       doctest::Contains("at least one sample"), DataError);
  CHECK_THROWS_WITH_AS(RbfNetwork::train(x, random_matrix(3, 3, 18), 1.0),
                       doctest::Contains("4 inputs but 3 targets"), DataError);
  CHECK_THROWS_WITH_AS(RbfNetwork::train(x, f, 0.0), doctest::Contains("sigma must be"), DataError);
  CHECK_THROWS_WITH_AS(RbfNetwork::train(x, f, -0.5), doctest::Contains("got -0.5"), DataError);
  CHECK_THROWS_AS(RbfNetwork::train(x, f, std::numeric_limits<double>::quiet_NaN()), DataError);
  CHECK_THROWS_AS(RbfNetwork::train(x, f, std::numeric_limits<double>::infinity()), DataError);

  Eigen::MatrixXd dup = x;
  dup.row(3) = dup.row(1);
  CHECK_THROWS_WITH_AS(RbfNetwork::train(dup, f, 1.0), doctest::Contains("inputs 1 and 3 coincide"), DataError);

  Eigen::MatrixXd nan_input = x;
  nan_input(2, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH_AS(RbfNetwork::train(nan_input, f, 1.0), doctest::Contains("input row 2 column 1"), DataError);
  Eigen::MatrixXd nan_target = f;
  nan_target(0, 2) = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH_AS(RbfNetwork::train(x, nan_target, 1.0), doctest::Contains("target row 0 column 2"), DataError);

  // Very wide Gaussians: every basis function looks alike, A is numerically singular.
  CHECK_THROWS_WITH_AS(RbfNetwork::train(rbn1_inputs(), random_matrix(31, 2, 19), 50.0),
                       doctest::Contains("condition number"), DataError);
}

TEST_CASE("rbf: from_parts refuses inconsistent parts") {
  const Eigen::MatrixXd c = random_matrix(3, 2, 20);
  const Eigen::MatrixXd w = random_matrix(3, 4, 21);
  CHECK_THROWS_AS(RbfNetwork::from_parts(c, Eigen::VectorXd::Ones(2), w), DataError);
  CHECK_THROWS_AS(RbfNetwork::from_parts(c, Eigen::VectorXd::Ones(3), random_matrix(2, 4, 22)), DataError);
  CHECK_THROWS_AS(RbfNetwork::from_parts(Eigen::MatrixXd(0, 2), Eigen::VectorXd(0), Eigen::MatrixXd(0, 4)), DataError);
  Eigen::VectorXd bad_sigma = Eigen::VectorXd::Ones(3);
  bad_sigma(1) = 0.0;
  CHECK_THROWS_WITH_AS(RbfNetwork::from_parts(c, bad_sigma, w), doctest::Contains("centre 1"), DataError);
  Eigen::MatrixXd nan_w = w;
  nan_w(2, 3) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(RbfNetwork::from_parts(c, Eigen::VectorXd::Ones(3), nan_w), DataError);
}
