// Training at scale: the progress/cancel callback (training_progress.h), threads, and
// the in-place Cholesky solve against the LU solve of the paper's matrix A.
#include <doctest/doctest.h>

#include <thread>

#include "core/synthetic_training.h"
#include "mien/model.h"
#include "mien/model_rbf.h"
#include "mien/rbf.h"

namespace {

mien::TrainOptions options_for(const std::string& kind, double sigma) {
  mien::TrainOptions o;
  o.kind = kind;
  o.sigma = sigma;
  return o;
}

Eigen::MatrixXd inputs_of(const std::vector<mien::TrainingSample>& samples) {
  Eigen::MatrixXd x(static_cast<Eigen::Index>(samples.size()), 6);
  for (std::size_t i = 0; i < samples.size(); ++i)
    for (int k = 0; k < 6; ++k) x(static_cast<Eigen::Index>(i), k) = samples[i].emotion[static_cast<std::size_t>(k)];
  return x;
}

Eigen::MatrixXd targets_of(const std::vector<mien::TrainingSample>& samples) {
  Eigen::MatrixXd f(static_cast<Eigen::Index>(samples.size()), 60);
  for (std::size_t i = 0; i < samples.size(); ++i)
    for (int k = 0; k < 60; ++k) f(static_cast<Eigen::Index>(i), k) = samples[i].displacement[static_cast<std::size_t>(k)];
  return f;
}

}  // namespace

TEST_CASE("training progress: monotone from 0 to 1, on the calling thread, ending with done") {
  // 400 samples: several blocks of the kernel matrix and of the factorization.
  const auto samples = mien::test::synthetic_training_samples(400);
  for (const std::string kind : {"rbn1", "additive"}) {
    CAPTURE(kind);
    auto o = options_for(kind, 0.3);
    o.threads = 2;
    std::vector<mien::TrainingProgress> seen;
    const auto caller = std::this_thread::get_id();
    bool other_thread = false;
    o.progress = [&](const mien::TrainingProgress& p) {
      if (std::this_thread::get_id() != caller) other_thread = true;
      seen.push_back(p);
      return true;
    };
    const mien::TrainResult r = mien::train_model(samples, o);
    REQUIRE(r.model);
    CHECK_FALSE(other_thread);
    REQUIRE(seen.size() >= 5);
    CHECK(seen.size() <= 400);  // "at most a few hundred": rate-limited
    CHECK(seen.front().fraction == 0.0);
    CHECK(seen.back().fraction == 1.0);
    CHECK(seen.back().stage == "done");
    bool factorization = false;
    for (std::size_t i = 1; i < seen.size(); ++i) {
      CHECK(seen[i].fraction >= seen[i - 1].fraction);
      CHECK(seen[i].seconds >= seen[i - 1].seconds);
      if (seen[i].stage == "training") factorization = true;
    }
    // Between the first and the last, the solve itself reports (not only start and end).
    std::size_t inside = 0;
    for (const auto& p : seen)
      if (p.fraction > 0.05 && p.fraction < 0.95) ++inside;
    CHECK(inside >= 3);
    if (kind == "rbn1") CHECK(factorization);
    CHECK(seen.back().samples >= 400);
  }
}

TEST_CASE("training progress: returning false cancels with TrainingCancelled and no more calls") {
  const auto samples = mien::test::synthetic_training_samples(400);
  for (const std::string kind : {"rbn1", "rbn2", "additive"}) {
    CAPTURE(kind);
    auto o = options_for(kind, 0.3);
    if (kind == "rbn2") {  // rbn2 needs full single emotions: cancel during preparation
      o.sigma = 1.0;
    }
    int calls = 0, after_cancel = 0;
    bool cancelled = false;
    o.progress = [&](const mien::TrainingProgress& p) {
      ++calls;
      if (cancelled) ++after_cancel;
      if (p.fraction > 0.2 || kind == "rbn2") cancelled = true;
      return !cancelled;
    };
    CHECK_THROWS_AS(mien::train_model(samples, o), mien::TrainingCancelled);
    CHECK(cancelled);
    CHECK(after_cancel == 0);
    CHECK(calls >= 1);
  }
  // The message, for front ends that show it.
  CHECK(std::string(mien::TrainingCancelled().what()) == "training cancelled");
}

TEST_CASE("training progress: an automatic sigma search reports each sigma and can be cancelled in it") {
  const auto samples = mien::test::synthetic_training_samples(60);
  auto o = options_for("rbn1", 0.3);
  o.sigma.reset();
  o.auto_sigma = true;
  o.sigma_grid = 6;
  std::vector<double> fractions;
  o.progress = [&](const mien::TrainingProgress& p) {
    fractions.push_back(p.fraction);
    return true;
  };
  const auto r = mien::train_model(samples, o);
  REQUIRE(r.sigma_search);
  CHECK(fractions.back() == 1.0);
  std::size_t in_search = 0;
  for (double f : fractions)
    if (f > 0.01 && f < 0.8) ++in_search;
  CHECK(in_search >= 5);  // one per sigma at least (the first sigma starts at 0.01)

  int calls = 0;
  o.progress = [&](const mien::TrainingProgress& p) {
    ++calls;
    return p.fraction < 0.3;  // stop in the middle of the search
  };
  CHECK_THROWS_AS(mien::train_model(samples, o), mien::TrainingCancelled);
}

TEST_CASE("training on one and on two threads gives the same model, and the solve matches LU on A") {
  const auto samples = mien::test::synthetic_training_samples(700, 5);
  const Eigen::MatrixXd x = inputs_of(samples), f = targets_of(samples);
  mien::RbfSolveOptions one, two;
  one.threads = 1;
  two.threads = 2;
  mien::TrainReport r1, r2;
  const double sigma = 0.3;
  const auto n1 = mien::RbfNetwork::train(x, f, sigma, &r1, one);
  const auto n2 = mien::RbfNetwork::train(x, f, sigma, &r2, two);
  MESSAGE("700 samples, sigma 0.3: cond_2(A) " << r1.condition_number << ", estimate " << r1.condition_estimate
                                                << ", max training error " << r1.max_training_error);
  REQUIRE(r1.condition_exact);
  CHECK(r1.condition_number < 1e9);  // a well-posed system, so the tolerances below mean something
  // The same factorization split over threads differently: equal to rounding.
  const double scale = n1.weights().cwiseAbs().maxCoeff();
  CHECK((n1.weights() - n2.weights()).cwiseAbs().maxCoeff() <= 1e-12 * r1.condition_number * scale);
  CHECK(r1.condition_estimate == doctest::Approx(r2.condition_estimate).epsilon(1e-6));

  // Reference: the paper's A W = F by partial-pivot LU, as training did before.
  const Eigen::MatrixXd a = mien::normalized_gaussian_matrix(x, x, Eigen::VectorXd::Constant(x.rows(), sigma));
  const Eigen::MatrixXd w = a.partialPivLu().solve(f);
  CHECK((n1.weights() - w).cwiseAbs().maxCoeff() <= 1e-13 * r1.condition_number * scale);
  // Exact interpolation, to rounding times the conditioning.
  CHECK(r1.max_training_error <= 1e-15 * r1.condition_number * f.cwiseAbs().maxCoeff() * 700);
  CHECK((a * n1.weights() - f).cwiseAbs().maxCoeff() == doctest::Approx(r1.max_training_error).epsilon(0.5));
  // The estimate is a lower bound of cond_1 and within a factor m of cond_2.
  CHECK(r1.condition_estimate <= 700.0 * r1.condition_number);
  CHECK(r1.condition_number <= 700.0 * r1.condition_estimate);
}

TEST_CASE("training above kExactConditionMaxSamples reports the estimate, not an SVD") {
  const auto samples = mien::test::synthetic_training_samples(mien::kExactConditionMaxSamples + 100, 9);
  auto o = options_for("rbn1", 0.15);
  const auto r = mien::train_model(samples, o);
  CHECK_FALSE(r.report.condition_exact);
  CHECK(r.report.condition_number == r.report.condition_estimate);
  CHECK(r.report.condition_number > 1.0);
  CHECK(r.report.condition_number < mien::kMaxRbfConditionNumber);
  CHECK(r.samples == samples.size());
  CHECK(r.report.max_training_error < 1e-6);
}

TEST_CASE("a numerically singular large system is refused with the condition in the message") {
  // sigma 3 on [0, 1]^6: every Gaussian is nearly flat, so the kernel is numerically singular.
  const auto samples = mien::test::synthetic_training_samples(300, 4);
  auto o = options_for("rbn1", 3.0);
  try {
    (void)mien::train_model(samples, o);
    FAIL("trained a singular system");
  } catch (const mien::DataError& e) {
    const std::string m = e.what();
    CHECK(m.find("numerically singular") != std::string::npos);
    CHECK(m.find("sigma 3") != std::string::npos);
    CHECK(m.find("301 samples") != std::string::npos);  // with the added neutral
  }
}
