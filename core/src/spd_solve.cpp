// Blocked in-place Cholesky on several threads, its solve, and a 1-norm condition
// estimate. See spd_solve.h.
#include "spd_solve.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <thread>
#include <vector>

namespace mien::detail {
namespace {

// Block width of the factorization: wide enough that the trailing update (a GEMM) runs
// at full speed, narrow enough that progress comes every ~1 % of a 10,000 system.
constexpr Eigen::Index kBlock = 128;

/// Runs task(t) for t in [0, count) on count threads (the caller runs task(0)) and
/// rethrows the first exception after all have finished.
void run_on_threads(int count, const std::function<void(int)>& task) {
  if (count <= 1) {
    task(0);
    return;
  }
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(count));
  std::vector<std::thread> workers;
  workers.reserve(static_cast<std::size_t>(count - 1));
  for (int t = 1; t < count; ++t)
    workers.emplace_back([&, t] {
      try {
        task(t);
      } catch (...) {
        errors[static_cast<std::size_t>(t)] = std::current_exception();
      }
    });
  try {
    task(0);
  } catch (...) {
    errors[0] = std::current_exception();
  }
  for (std::thread& w : workers) w.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace

int resolve_threads(int requested) {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw > 0 ? static_cast<int>(hw) : 1;
}

void parallel_for(Eigen::Index n, int threads, const std::function<void(Eigen::Index, Eigen::Index)>& body) {
  if (n <= 0) return;
  const int count = static_cast<int>(std::clamp<Eigen::Index>(threads, 1, n));
  run_on_threads(count, [&](int t) {
    const Eigen::Index begin = n * t / count, end = n * (t + 1) / count;
    if (begin < end) body(begin, end);
  });
}

bool cholesky_in_place(Eigen::MatrixXd& a, int threads, const std::function<void(double)>& tick) {
  const Eigen::Index n = a.rows();
  threads = std::max(1, threads);
  for (Eigen::Index k = 0; k < n; k += kBlock) {
    const Eigen::Index b = std::min(kBlock, n - k), rest = n - k - b;
    {
      Eigen::Ref<Eigen::MatrixXd> a11 = a.block(k, k, b, b);
      Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(a11);  // in place: a11 becomes L11
      if (llt.info() != Eigen::Success) return false;
    }
    if (rest > 0) {
      const auto l11 = a.block(k, k, b, b);
      // A21 <- A21 L11^-T, rows independent.
      parallel_for(rest, rest >= 4 * kBlock ? threads : 1, [&](Eigen::Index r0, Eigen::Index r1) {
        auto rows = a.block(k + b + r0, k, r1 - r0, b);
        l11.adjoint().template triangularView<Eigen::Upper>().template solveInPlace<Eigen::OnTheRight>(rows);
      });
      // A22 <- A22 - A21 A21^T, lower triangle, over column ranges of equal work (the
      // column c of the trapezoid has rest - c entries, so the cuts are at
      // rest (1 - sqrt(1 - t / T))). Each range also fills the upper part of its own
      // diagonal square, which is scratch.
      const int count = rest >= 2 * kBlock ? threads : 1;
      std::vector<Eigen::Index> cuts(static_cast<std::size_t>(count) + 1);
      for (int t = 0; t <= count; ++t)
        cuts[static_cast<std::size_t>(t)] = static_cast<Eigen::Index>(
            std::llround(static_cast<double>(rest) * (1.0 - std::sqrt(1.0 - static_cast<double>(t) / count))));
      cuts.back() = rest;
      const auto a21 = a.block(k + b, k, rest, b);
      run_on_threads(count, [&](int t) {
        const Eigen::Index c0 = cuts[static_cast<std::size_t>(t)], c1 = cuts[static_cast<std::size_t>(t) + 1];
        if (c0 >= c1) return;
        a.block(k + b + c0, k + b + c0, rest - c0, c1 - c0).noalias() -=
            a21.middleRows(c0, rest - c0) * a21.middleRows(c0, c1 - c0).transpose();
      });
    }
    const double left = static_cast<double>(rest) / static_cast<double>(n);
    if (tick) tick(1.0 - left * left * left);
  }
  return true;
}

void cholesky_solve_in_place(const Eigen::MatrixXd& l, Eigen::MatrixXd& b, int threads) {
  parallel_for(b.cols(), threads, [&](Eigen::Index c0, Eigen::Index c1) {
    auto cols = b.middleCols(c0, c1 - c0);
    l.triangularView<Eigen::Lower>().solveInPlace(cols);
    l.triangularView<Eigen::Lower>().adjoint().solveInPlace(cols);
  });
}

double estimate_inverse_norm1(Eigen::Index n, const std::function<void(Eigen::VectorXd&)>& solve,
                              const std::function<void(Eigen::VectorXd&)>& solve_transpose) {
  if (n == 0) return 0.0;
  auto sign = [](const Eigen::VectorXd& v) {
    return v.unaryExpr([](double x) { return x >= 0.0 ? 1.0 : -1.0; }).eval();
  };
  Eigen::VectorXd x = Eigen::VectorXd::Constant(n, 1.0 / static_cast<double>(n));
  solve(x);
  double estimate = x.lpNorm<1>();
  if (n == 1) return estimate;
  Eigen::VectorXd xi = sign(x);
  Eigen::VectorXd z = xi;
  solve_transpose(z);
  Eigen::Index j = 0;
  z.cwiseAbs().maxCoeff(&j);
  for (int iteration = 0; iteration < 4; ++iteration) {
    x.setZero();
    x(j) = 1.0;
    solve(x);
    const double next = x.lpNorm<1>();
    const Eigen::VectorXd next_sign = sign(x);
    if (next <= estimate || next_sign == xi) {
      estimate = std::max(estimate, next);
      break;
    }
    estimate = next;
    xi = next_sign;
    z = xi;
    solve_transpose(z);
    const Eigen::Index last = j;
    z.cwiseAbs().maxCoeff(&j);
    if (std::abs(z(last)) >= std::abs(z(j))) break;
  }
  // Higham's extra test vector, which catches the matrices that fool the iteration.
  for (Eigen::Index i = 0; i < n; ++i)
    x(i) = (i % 2 == 0 ? 1.0 : -1.0) * (1.0 + static_cast<double>(i) / static_cast<double>(n - 1));
  solve(x);
  return std::max(estimate, 2.0 * x.lpNorm<1>() / (3.0 * static_cast<double>(n)));
}

}  // namespace mien::detail
