#pragma once
/// Cholesky factorisation M = L Lᵀ of a joint-space mass matrix, and solves with it.
///
/// Unblocked and written out, for the small matrices of robot arms: no temporary, no heap for a
/// run-time sized matrix either (unlike Eigen's LLT, whose blocked path is compiled in for dynamic
/// sizes), any scalar type. The factor keeps L in the lower triangle and the reciprocals of its
/// diagonal separately, so a solve needs no division.
#include <cmath>

#include "conga/dynamics/types.hpp"

namespace conga::dynamics {

/// Factor a symmetric positive definite M (only its lower triangle is read) into L, with
/// inverse_diagonal[j] = 1 / L(j, j). Returns false — leaving L unspecified — when M is not
/// positive definite or not finite. Cost n³/6 multiply-adds and n square roots.
template <class T, int N>
inline bool cholesky_factor(const JointMatrix<T, N>& M,
                            JointMatrix<T, N>& L,
                            JointVector<T, N>& inverse_diagonal) {
  using std::isfinite;
  using std::sqrt;
  const Eigen::Index n = M.rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    T d = M(j, j);
    for (Eigen::Index k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
    if (!(d > T(0)) || !isfinite(d)) return false;
    const T ljj = sqrt(d);
    const T inv = T(1) / ljj;
    L(j, j) = ljj;
    inverse_diagonal[j] = inv;
    for (Eigen::Index i = j + 1; i < n; ++i) {
      T s = M(i, j);
      for (Eigen::Index k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
      L(i, j) = s * inv;
    }
  }
  return true;
}

/// x ← M⁻¹ x with M = L Lᵀ from cholesky_factor: L y = x, then Lᵀ x = y.
template <class T, int N>
inline void cholesky_solve_in_place(const JointMatrix<T, N>& L,
                                    const JointVector<T, N>& inverse_diagonal,
                                    JointVector<T, N>& x) {
  const Eigen::Index n = L.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    T s = x[i];
    for (Eigen::Index k = 0; k < i; ++k) s -= L(i, k) * x[k];
    x[i] = s * inverse_diagonal[i];
  }
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    T s = x[i];
    for (Eigen::Index k = i + 1; k < n; ++k) s -= L(k, i) * x[k];
    x[i] = s * inverse_diagonal[i];
  }
}

}  // namespace conga::dynamics
