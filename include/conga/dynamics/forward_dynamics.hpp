#pragma once
/// Forward dynamics q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − g(q) + Jᵀ w_ext).
///
/// Two routes: `forward_dynamics_crba` (mass matrix by CRBA, nonlinear effects by RNEA, then a
/// Cholesky solve) and `aba` (aba.hpp). `forward_dynamics` is the one measured faster at the
/// Panda's 7 joints (docs/math/dynamics.md §6 and benchmarks/dynamics/): CRBA + Cholesky. The
/// Cholesky factor is left in data.mass_matrix_factor, so a caller that needs M⁻¹ b for other
/// right-hand sides at the same q gets them for the price of two triangular solves
/// (`cholesky_solve_in_place`).
#include <stdexcept>
#include <type_traits>

#include "conga/dynamics/aba.hpp"
#include "conga/dynamics/cholesky.hpp"
#include "conga/dynamics/crba.hpp"
#include "conga/dynamics/data.hpp"
#include "conga/dynamics/friction.hpp"
#include "conga/dynamics/model.hpp"
#include "conga/dynamics/rnea.hpp"

namespace conga::dynamics {

/// q̈ via CRBA + RNEA + Cholesky, into data.ddq (also returned). data.mass_matrix and
/// data.mass_matrix_factor hold M(q) and its Cholesky factor afterwards, data.tau the nonlinear
/// effects.
/// Throws std::invalid_argument for a non-finite or wrongly sized input, and std::runtime_error
/// if M is not positive definite — a joint that moves no mass or inertia (e.g. a massless tip).
template <class T, int N>
inline const JointVector<T, N>& forward_dynamics_crba(
    const Model<T, N>& model,
    Data<T, N>& data,
    const std::type_identity_t<JointVector<T, N>>& q,
    const std::type_identity_t<JointVector<T, N>>& qd,
    const std::type_identity_t<JointVector<T, N>>& tau,
    const ExternalWrench<T>* external_wrench = nullptr) {
  detail::check_input(model, tau, "tau");
  detail::check_input(model, qd, "qd");
  // One set of joint transforms (one sin/cos per joint) for both passes.
  update_joint_transforms(model, data, q);
  detail::mass_matrix_from_transforms(model, data);
  detail::rnea_sweep<true, false, true>(model, data, q, &qd, nullptr, external_wrench);
  if (!cholesky_factor(data.mass_matrix, data.mass_matrix_factor,
                       data.mass_matrix_factor_inverse_diagonal))
    throw std::runtime_error(
        "conga::dynamics::forward_dynamics: the mass matrix is not positive definite (some joint "
        "moves no mass or inertia, or the model's inertias are not physical)");
  data.ddq = tau - data.tau;
  cholesky_solve_in_place(data.mass_matrix_factor, data.mass_matrix_factor_inverse_diagonal,
                          data.ddq);
  return data.ddq;
}

/// q̈ = M⁻¹(τ − C q̇ − g + Jᵀ w_ext), the recommended route (CRBA + Cholesky at 7 joints).
template <class T, int N>
inline const JointVector<T, N>& forward_dynamics(
    const Model<T, N>& model,
    Data<T, N>& data,
    const std::type_identity_t<JointVector<T, N>>& q,
    const std::type_identity_t<JointVector<T, N>>& qd,
    const std::type_identity_t<JointVector<T, N>>& tau,
    const ExternalWrench<T>* external_wrench = nullptr) {
  return forward_dynamics_crba(model, data, q, qd, tau, external_wrench);
}

/// Forward dynamics of the chain with joint friction: the motors apply τ, friction takes
/// τ_f(q̇) of it (friction.hpp sign convention), q̈ = M⁻¹(τ − τ_f(q̇) − C q̇ − g + Jᵀ w_ext).
template <class T, int N>
inline const JointVector<T, N>& forward_dynamics(
    const Model<T, N>& model,
    Data<T, N>& data,
    const std::type_identity_t<JointVector<T, N>>& q,
    const std::type_identity_t<JointVector<T, N>>& qd,
    const std::type_identity_t<JointVector<T, N>>& tau,
    const JointFriction<T, N>& friction,
    const ExternalWrench<T>* external_wrench = nullptr) {
  detail::check_input(model, tau, "tau");
  data.ddq = tau;  // used as scratch for the net torque; aliasing below is coefficient-wise
  add_friction_torque(friction, qd, T(-1), data.ddq);
  return forward_dynamics_crba(model, data, q, qd, data.ddq, external_wrench);
}

}  // namespace conga::dynamics
