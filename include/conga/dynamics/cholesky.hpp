#pragma once
/// Cholesky factorisation M = L Lᵀ of a joint-space mass matrix, and solves with it: the
/// library's one kernel (conga/common/detail/cholesky.hpp) on the dynamics' joint matrices. The
/// factor keeps L in the lower triangle and the reciprocals of its diagonal separately, so a
/// solve needs no division. No temporary, no heap for a run-time sized matrix either, any scalar.
#include "conga/common/detail/cholesky.hpp"
#include "conga/dynamics/types.hpp"

namespace conga::dynamics {

/// Factor a symmetric positive definite M (only its lower triangle is read) into L, with
/// inverse_diagonal[j] = 1 / L(j, j). Returns false — leaving L unspecified — when M is not
/// positive definite or not finite. Cost n³/6 multiply-adds and n square roots. L may be M.
template <class T, int N>
inline bool cholesky_factor(const JointMatrix<T, N>& M,
                            JointMatrix<T, N>& L,
                            JointVector<T, N>& inverse_diagonal) {
  if (&L != &M) L.template triangularView<Eigen::Lower>() = M;
  return conga::detail::cholesky_in_place(L, inverse_diagonal.data());
}

/// x ← M⁻¹ x with M = L Lᵀ from cholesky_factor: L y = x, then Lᵀ x = y.
template <class T, int N>
inline void cholesky_solve_in_place(const JointMatrix<T, N>& L,
                                    const JointVector<T, N>& inverse_diagonal,
                                    JointVector<T, N>& x) {
  conga::detail::cholesky_solve_in_place(L, x, inverse_diagonal.data());
}

}  // namespace conga::dynamics
