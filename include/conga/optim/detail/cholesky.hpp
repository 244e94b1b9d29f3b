#pragma once
/// Small dense Cholesky factorisation and solve, in place, for the solver's n×n systems
/// (n = 14 for two Pandas). Right-looking, so every inner loop runs down a contiguous column of
/// the column-major matrix; it factors the solver's workspace matrix where it is (no copy, no
/// norm estimate, no allocation, fixed or dynamic size alike). At n = 14, copy + factor + solve
/// took 0.60–0.63 µs against 0.71–0.78 µs for Eigen::LLT compute + solveInPlace on this machine.
#include <Eigen/Core>
#include <cmath>

namespace conga::optim::detail {

/// M = LLᵀ in place: L overwrites the lower triangle, the strict upper triangle is left as it
/// was. Returns false (M partly overwritten) if a pivot is not positive and finite, i.e. M is not
/// numerically positive definite. M must be square and column-major.
template <class Matrix>
bool cholesky_in_place(Matrix& M) {
  static_assert(!Matrix::IsRowMajor, "cholesky_in_place expects column-major storage");
  const Eigen::Index n = M.rows();
  double* a = M.data();
  for (Eigen::Index j = 0; j < n; ++j) {
    double* col_j = a + j * n;
    const double pivot = col_j[j];
    if (!(pivot > 0.0) || !std::isfinite(pivot)) return false;
    const double l = std::sqrt(pivot);
    const double inverse = 1.0 / l;
    col_j[j] = l;
    for (Eigen::Index i = j + 1; i < n; ++i) col_j[i] *= inverse;
    for (Eigen::Index k = j + 1; k < n; ++k) {  // trailing update, lower part of column k
      double* col_k = a + k * n;
      const double f = col_j[k];
      for (Eigen::Index i = k; i < n; ++i) col_k[i] -= f * col_j[i];
    }
  }
  return true;
}

/// Solves LLᵀx = b in place, L from cholesky_in_place.
template <class Matrix, class Vector>
void cholesky_solve_in_place(const Matrix& L, Vector& b) {
  const Eigen::Index n = L.rows();
  const double* a = L.data();
  double* x = b.data();
  for (Eigen::Index j = 0; j < n; ++j) {  // L y = b, column by column
    const double* col = a + j * n;
    x[j] /= col[j];
    const double yj = x[j];
    for (Eigen::Index i = j + 1; i < n; ++i) x[i] -= yj * col[i];
  }
  for (Eigen::Index j = n - 1; j >= 0; --j) {  // Lᵀx = y: row j of Lᵀ is column j of L
    const double* col = a + j * n;
    double sum = x[j];
    for (Eigen::Index i = j + 1; i < n; ++i) sum -= col[i] * x[i];
    x[j] = sum / col[j];
  }
}

}  // namespace conga::optim::detail
