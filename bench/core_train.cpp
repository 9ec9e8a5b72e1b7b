// Training at scale (issue 12 item 6): rbn1 on 1,000, 3,000 and 10,000 synthetic
// samples (tests/core/synthetic_training.h: distinct emotion vectors in [0, 1]^6, 60
// smooth outputs), on one and on two threads, with the wall time and the memory the
// training needed on top of what the process held before it (peak resident set,
// VmHWM, reset before each run through /proc/self/clear_refs).
// Before this solver (LU of A, an SVD for the condition, copies) the issue measured
// 10,000 samples at 114 s and 2.45 GB on one thread; BM_TrainLuReference keeps that
// solver's core (PartialPivLU of A + the SVD) for the smaller sizes to compare.
#include <benchmark/benchmark.h>

#include <fstream>
#include <map>
#include <string>

#include "core/synthetic_training.h"
#include "mien/model.h"
#include "mien/rbf.h"

namespace {

// The kernel's width: small enough that 10,000 inputs in [0, 1]^6 stay far from
// singular (condition ~1e8 at 10,000), large enough that the matrix is not diagonal.
constexpr double kSigma = 0.1;

long status_kb(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::string key = std::string(field) + ":";
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return std::stol(line.substr(key.size()));
  return -1;
}

/// Resets VmHWM to the current resident set (Linux 4.0+); returns the resident set.
long reset_peak_kb() {
  std::ofstream("/proc/self/clear_refs") << "5";
  return status_kb("VmRSS");
}

const std::vector<mien::TrainingSample>& samples(std::size_t m) {
  static std::map<std::size_t, std::vector<mien::TrainingSample>> cache;
  auto& s = cache[m];
  if (s.empty()) s = mien::test::synthetic_training_samples(m);
  return s;
}

void BM_TrainRbn1(benchmark::State& state) {
  const auto m = static_cast<std::size_t>(state.range(0));
  const auto& set = samples(m);
  mien::TrainOptions o;
  o.kind = mien::model_kind::rbn1;
  o.sigma = kSigma;
  o.threads = static_cast<int>(state.range(1));
  double peak_mb = 0.0, cond = 0.0, error = 0.0;
  for (auto _ : state) {
    const long before = reset_peak_kb();
    mien::TrainResult r = mien::train_model(set, o);
    peak_mb = static_cast<double>(status_kb("VmHWM") - before) / 1024.0;
    cond = r.report.condition_number;
    error = r.report.max_training_error;
    benchmark::DoNotOptimize(r.model.get());
  }
  state.counters["peak_extra_MB"] = peak_mb;
  state.counters["cond"] = cond;
  state.counters["max_train_err"] = error;
}
BENCHMARK(BM_TrainRbn1)
    ->ArgNames({"samples", "threads"})
    ->Args({1000, 1})->Args({1000, 2})
    ->Args({3000, 1})->Args({3000, 2})
    ->Args({10000, 1})->Args({10000, 2})
    ->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

/// The solver training used before: the normalized matrix A, its LU, and an SVD for
/// the exact condition number, all as separate m x m matrices.
void BM_TrainLuReference(benchmark::State& state) {
  const auto m = static_cast<std::size_t>(state.range(0));
  const auto& set = samples(m);
  Eigen::MatrixXd x(static_cast<Eigen::Index>(m), 6), f(static_cast<Eigen::Index>(m), 60);
  for (std::size_t i = 0; i < m; ++i) {
    for (int k = 0; k < 6; ++k) x(static_cast<Eigen::Index>(i), k) = set[i].emotion[static_cast<std::size_t>(k)];
    for (int k = 0; k < 60; ++k) f(static_cast<Eigen::Index>(i), k) = set[i].displacement[static_cast<std::size_t>(k)];
  }
  double peak_mb = 0.0;
  for (auto _ : state) {
    const long before = reset_peak_kb();
    const Eigen::MatrixXd a =
        mien::normalized_gaussian_matrix(x, x, Eigen::VectorXd::Constant(x.rows(), kSigma));
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
    const Eigen::MatrixXd w = lu.solve(f);
    const double cond = mien::condition_number_2norm(a);
    peak_mb = static_cast<double>(status_kb("VmHWM") - before) / 1024.0;
    benchmark::DoNotOptimize(w.data());
    benchmark::DoNotOptimize(cond);
  }
  state.counters["peak_extra_MB"] = peak_mb;
}
BENCHMARK(BM_TrainLuReference)->ArgName("samples")->Arg(1000)->Arg(3000)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace
