// RBF network speed: the paper trained RBN1 (30 images) in 3.6 s on a Sparc20 (Table 1).
// Targets: RBN1 training under 100 us, one evaluation under 2 us.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "mien/model.h"
#include "mien/rbf.h"
#include "mien/sigma_selection.h"

namespace {

/// RBN1's layout: 6 emotions x degrees 1.0 ... 0.6 plus the neutral (31 x 6), with
/// smooth 60-value outputs.
struct Rbn1Data {
  Eigen::MatrixXd inputs = Eigen::MatrixXd::Zero(31, 6);
  Eigen::MatrixXd targets = Eigen::MatrixXd::Zero(31, 60);
  Rbn1Data() {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Eigen::MatrixXd proto(6, 60);
    for (Eigen::Index i = 0; i < proto.size(); ++i) proto.data()[i] = u(rng);
    int row = 0;
    for (int e = 0; e < 6; ++e)
      for (int d = 0; d < 5; ++d, ++row) {
        const double degree = 1.0 - 0.1 * d;
        inputs(row, e) = degree;
        targets.row(row) = std::pow(degree, 1.5) * proto.row(e);
      }
  }
};

const Rbn1Data& data() {
  static const Rbn1Data d;
  return d;
}

void BM_Rbn1Train(benchmark::State& state) {
  const auto& d = data();
  for (auto _ : state) {
    auto net = mien::RbfNetwork::train(d.inputs, d.targets, 0.5);
    benchmark::DoNotOptimize(net.weights().data());
  }
}
BENCHMARK(BM_Rbn1Train)->Unit(benchmark::kMicrosecond);

void BM_Rbn1TrainWithReport(benchmark::State& state) {
  // Plus the report: the exact 2-norm condition number (an SVD) and the training error.
  const auto& d = data();
  for (auto _ : state) {
    mien::TrainReport report;
    auto net = mien::RbfNetwork::train(d.inputs, d.targets, 0.5, &report);
    benchmark::DoNotOptimize(net.weights().data());
    benchmark::DoNotOptimize(report.condition_number);
  }
}
BENCHMARK(BM_Rbn1TrainWithReport)->Unit(benchmark::kMicrosecond);

void BM_Rbn1TrainModel(benchmark::State& state) {
  // The whole model: sample checks, standardization, solve, the training-error pass.
  std::vector<mien::TrainingSample> samples;
  const auto& d = data();
  for (Eigen::Index i = 0; i < 30; ++i) {
    mien::TrainingSample s;
    for (std::size_t e = 0; e < 6; ++e) s.emotion[e] = d.inputs(i, static_cast<Eigen::Index>(e));
    for (Eigen::Index k = 0; k < 60; ++k) s.displacement.push_back(d.targets(i, k));
    s.source = "bench";
    samples.push_back(s);
  }
  mien::TrainOptions o;
  o.kind = mien::model_kind::rbn1;
  for (auto _ : state) {
    auto r = mien::train_model(samples, o);
    benchmark::DoNotOptimize(r.model.get());
  }
}
BENCHMARK(BM_Rbn1TrainModel)->Unit(benchmark::kMicrosecond);

void BM_Rbn1Evaluate(benchmark::State& state) {
  const auto& d = data();
  const auto net = mien::RbfNetwork::train(d.inputs, d.targets, 0.5);
  const double x[6] = {0.7, 0.2, 0.0, 0.0, 0.1, 0.0};
  double out[60];
  for (auto _ : state) {
    net.evaluate_into(x, out);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Rbn1Evaluate)->Unit(benchmark::kNanosecond);

void BM_Rbn2Evaluate(benchmark::State& state) {
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(7, 6);
  for (int e = 0; e < 6; ++e) x(e, e) = 1.0;
  const auto net = mien::RbfNetwork::train(x, data().targets.topRows(7), 1.0);
  const double in[6] = {0.7, 0.2, 0.0, 0.0, 0.1, 0.0};
  double out[60];
  for (auto _ : state) {
    net.evaluate_into(in, out);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Rbn2Evaluate)->Unit(benchmark::kNanosecond);

void BM_Rbn1AutoSigma(benchmark::State& state) {
  const auto& d = data();
  for (auto _ : state) {
    auto s = mien::choose_sigma_loo(d.inputs, d.targets, 25);
    benchmark::DoNotOptimize(s.best_sigma);
  }
}
BENCHMARK(BM_Rbn1AutoSigma)->Unit(benchmark::kMillisecond);

}  // namespace
