#pragma once
/// The library's one small dense Cholesky factorisation M = L Lᵀ and its solves, in place: the
/// solver's n×n normal equations (n = 14 for two Pandas), the dynamics' mass matrix and the
/// plant's contact systems. Right-looking, so every inner loop runs down a contiguous column of
/// the column-major matrix; no copy, no norm estimate, no allocation, fixed or run-time size and
/// any scalar type (double, float, ceres::Jet). At n = 14 copy + factor + solve took
/// 0.60–0.63 µs against 0.71–0.78 µs for Eigen::LLT compute + solveInPlace.
///
/// Each entry of L is M(i, j) − Σ_k L(i, k) L(j, k) (k ascending) times 1 / L(j, j): the same
/// operations in the same order as the left-looking (dot-product) form, so both give the same
/// bits.
#include <Eigen/Core>
#include <cmath>
#include <type_traits>

namespace conga::detail {

// Fixed sizes (the solver's 14 × 14, a 7-joint mass matrix) factor with the same loops, their
// trip counts known and fully unrolled: the same operations in the same order, so the same bits,
// and a 14 × 14 factorisation took 157 ns against 218 ns with run-time bounds. (The solves stay
// generic: unrolled, g++ contracted their multiply-adds differently, which changed the last bits
// of every solver path.) Only up to 16 × 16, past which unrolling would only grow the code.
#define CONGA_DETAIL_UNROLL _Pragma("GCC unroll 16")

template <int n, class T>
bool cholesky_fixed(T* a, T* inverse_diagonal) {
  using std::isfinite;
  using std::sqrt;
  CONGA_DETAIL_UNROLL
  for (int j = 0; j < n; ++j) {
    T* col_j = a + j * n;
    const T pivot = col_j[j];
    if (!(pivot > T(0)) || !isfinite(pivot)) return false;
    const T l = sqrt(pivot);
    const T inverse = T(1) / l;
    col_j[j] = l;
    if (inverse_diagonal != nullptr) inverse_diagonal[j] = inverse;
    CONGA_DETAIL_UNROLL
    for (int i = j + 1; i < n; ++i) col_j[i] *= inverse;
    CONGA_DETAIL_UNROLL
    for (int k = j + 1; k < n; ++k) {
      T* col_k = a + k * n;
      const T f = col_j[k];
      CONGA_DETAIL_UNROLL
      for (int i = k; i < n; ++i) col_k[i] -= f * col_j[i];
    }
  }
  return true;
}

#undef CONGA_DETAIL_UNROLL

/// Unrolled for fixed sizes of a plain floating-point scalar (a Jet or a pack would only grow).
template <class Matrix>
inline constexpr bool unrolled_cholesky_v = std::is_floating_point_v<typename Matrix::Scalar> &&
                                            (Matrix::RowsAtCompileTime != Eigen::Dynamic) &&
                                            (Matrix::RowsAtCompileTime <= 16);

/// M = L Lᵀ in place: L overwrites the lower triangle, the strict upper triangle is left as it
/// was; if `inverse_diagonal` is not null, inverse_diagonal[j] = 1 / L(j, j). Returns false (M
/// partly overwritten) if a pivot is not positive and finite, i.e. M is not numerically positive
/// definite. M must be square and column-major with contiguous columns.
template <class Matrix>
bool cholesky_in_place(Matrix& M, typename Matrix::Scalar* inverse_diagonal = nullptr) {
  static_assert(!Matrix::IsRowMajor, "cholesky_in_place expects column-major storage");
  using T = typename Matrix::Scalar;
  using std::isfinite;
  using std::sqrt;
  if constexpr (unrolled_cholesky_v<Matrix>) {
    return cholesky_fixed<Matrix::RowsAtCompileTime>(M.data(), inverse_diagonal);
  }
  const Eigen::Index n = M.rows();
  T* a = M.data();
  for (Eigen::Index j = 0; j < n; ++j) {
    T* col_j = a + j * n;
    const T pivot = col_j[j];
    if (!(pivot > T(0)) || !isfinite(pivot)) return false;
    const T l = sqrt(pivot);
    const T inverse = T(1) / l;
    col_j[j] = l;
    if (inverse_diagonal != nullptr) inverse_diagonal[j] = inverse;
    for (Eigen::Index i = j + 1; i < n; ++i) col_j[i] *= inverse;
    for (Eigen::Index k = j + 1; k < n; ++k) {  // trailing update, lower part of column k
      T* col_k = a + k * n;
      const T f = col_j[k];
      for (Eigen::Index i = k; i < n; ++i) col_k[i] -= f * col_j[i];
    }
  }
  return true;
}

/// Solves L Lᵀ x = b in place (b → x), L from cholesky_in_place: L y = b column by column, then
/// Lᵀ x = y (row j of Lᵀ is column j of L). With `inverse_diagonal` (from cholesky_in_place) the
/// divisions by L(j, j) become multiplications by its stored reciprocal, which gives other bits:
/// each caller keeps the one form it has always used.
template <class Matrix, class Vector>
void cholesky_solve_in_place(const Matrix& L,
                             Vector& b,
                             const typename Matrix::Scalar* inverse_diagonal = nullptr) {
  static_assert(!Matrix::IsRowMajor, "cholesky_solve_in_place expects column-major storage");
  using T = typename Matrix::Scalar;
  const Eigen::Index n = L.rows();
  const T* a = L.data();
  T* x = b.data();
  for (Eigen::Index j = 0; j < n; ++j) {
    const T* col = a + j * n;
    if (inverse_diagonal != nullptr) {
      x[j] *= inverse_diagonal[j];
    } else {
      x[j] /= col[j];
    }
    const T yj = x[j];
    for (Eigen::Index i = j + 1; i < n; ++i) x[i] -= yj * col[i];
  }
  for (Eigen::Index j = n - 1; j >= 0; --j) {
    const T* col = a + j * n;
    T sum = x[j];
    for (Eigen::Index i = j + 1; i < n; ++i) sum -= col[i] * x[i];
    x[j] = inverse_diagonal != nullptr ? sum * inverse_diagonal[j] : sum / col[j];
  }
}

}  // namespace conga::detail
