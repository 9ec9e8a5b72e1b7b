#pragma once
// The linear algebra under training (rbf.cpp, model_additive.cpp): a symmetric positive
// definite Gaussian kernel system, solved in place on several threads with progress.
//
// Why not Eigen's PartialPivLU on the normalized matrix A (what training used first):
// A = diag(1/D) Phi with Phi the Gaussian kernel, symmetric positive definite for
// distinct inputs, so A W = F is Phi W = diag(D) F. A Cholesky factorization of Phi
// needs half the flops of LU, no pivoting, and can overwrite Phi, so 10,000 samples
// need one 10,000^2 matrix (800 MB) instead of A, its LU copy and an SVD's copies
// (2.45 GB measured). The factorization is blocked (right-looking, like Eigen's LLT) so
// that the trailing updates, which hold nearly all the flops, run on several threads
// over independent column ranges, and so that the caller hears from it after every
// block (progress, cancel).

#include <functional>

#include <Eigen/Dense>

namespace mien::detail {

/// 0 = every hardware thread; otherwise at least 1.
int resolve_threads(int requested);

/// Runs body(begin, end) over [0, n) split into `threads` contiguous ranges (the calling
/// thread takes one). Ranges of equal length; body must be thread-safe across ranges.
void parallel_for(Eigen::Index n, int threads, const std::function<void(Eigen::Index, Eigen::Index)>& body);

/// Lower Cholesky factor of the symmetric positive definite `a`, in place: reads the
/// lower triangle, leaves L there (the strict upper triangle is scratch). `tick(f)` is
/// called on the calling thread after each block with the share of the flops done
/// (0..1); it may throw to stop. Returns false when a pivot is not positive (the matrix
/// is not positive definite in double precision: numerically singular).
bool cholesky_in_place(Eigen::MatrixXd& a, int threads, const std::function<void(double)>& tick);

/// Solves L L^T X = B in place (B's columns split over threads). `l` from cholesky_in_place.
void cholesky_solve_in_place(const Eigen::MatrixXd& l, Eigen::MatrixXd& b, int threads);

/// Estimate of ||M^-1||_1 for an n x n M given solvers for M x = y and M^T x = y (in
/// place): Hager's method as in LAPACK's dlacon (at most 5 iterations). A lower bound
/// that is almost always within a factor of a few of the true norm.
double estimate_inverse_norm1(Eigen::Index n, const std::function<void(Eigen::VectorXd&)>& solve,
                              const std::function<void(Eigen::VectorXd&)>& solve_transpose);

}  // namespace mien::detail
