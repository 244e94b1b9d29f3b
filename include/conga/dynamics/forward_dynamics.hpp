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
#include "conga/dynamics/status.hpp"

namespace conga::dynamics {
namespace detail {

/// CRBA + RNEA + Cholesky on τ already copied into data.net_torque, without checks. q and q̇ are
/// read before any output is written and τ was copied first, so every input may be an output of
/// this Data (`forward_dynamics(m, d, q, qd, gravity_torque(m, d, q))` is gravity compensation).
/// Returns false (data.qdd untouched) when M(q) is not positive definite.
template <class T, int N, class Q, class Qd>
inline bool forward_dynamics_from_net_torque(const Model<T, N>& model,
                                             Data<T, N>& data,
                                             const Q& q,
                                             const Qd& qd,
                                             const ExternalWrench<T>* external_wrench) {
  // One set of joint transforms (one sin/cos per joint) for both passes.
  joint_transforms_unchecked(model, data, q);
  mass_matrix_from_transforms(model, data);
  rnea_sweep<true, false, true>(model, data, q, &qd, no_joint_vector<T, N>(), external_wrench);
  if (!cholesky_factor(data.mass_matrix, data.mass_matrix_factor,
                       data.mass_matrix_factor_inverse_diagonal))
    return false;
  data.qdd = data.net_torque - data.tau;
  cholesky_solve_in_place(data.mass_matrix_factor, data.mass_matrix_factor_inverse_diagonal,
                          data.qdd);
  return true;
}

template <class T, int N, class Dq, class Dqd, class Dtau>
inline void check_forward_dynamics_inputs(const Model<T, N>& model,
                                          const Data<T, N>& data,
                                          const Eigen::MatrixBase<Dq>& q,
                                          const Eigen::MatrixBase<Dqd>& qd,
                                          const Eigen::MatrixBase<Dtau>& tau,
                                          const ExternalWrench<T>* external_wrench) {
  check_data(model, data, "forward_dynamics");
  check_input(model, q, "q");
  check_input(model, qd, "qd");
  check_input(model, tau, "tau");
  check_wrench(external_wrench);
}

template <class T, int N, class Dq, class Dqd, class Dtau>
[[nodiscard]] inline Status forward_dynamics_input_status(
    const Model<T, N>& model,
    const Data<T, N>& data,
    const Eigen::MatrixBase<Dq>& q,
    const Eigen::MatrixBase<Dqd>& qd,
    const Eigen::MatrixBase<Dtau>& tau,
    const ExternalWrench<T>* external_wrench) noexcept {
  return first_failure({data_status(model, data), input_status(model, q), input_status(model, qd),
                        input_status(model, tau), wrench_status(external_wrench)});
}

[[noreturn]] inline void throw_not_positive_definite() {
  throw std::runtime_error(
      "conga::dynamics::forward_dynamics: the mass matrix is not positive definite (some joint "
      "moves no mass or inertia, or the model's inertias are not physical)");
}

}  // namespace detail

/// q̈ via CRBA + RNEA + Cholesky, into data.qdd (also returned). data.mass_matrix and
/// data.mass_matrix_factor hold M(q) and its Cholesky factor afterwards, data.tau the nonlinear
/// effects. Any input may be an output held in the same Data.
/// Throws std::invalid_argument for a Data of another model or a non-finite or wrongly sized
/// input, and std::runtime_error if M is not positive definite — a joint that moves no mass or
/// inertia (e.g. a massless tip). `try_forward_dynamics` reports the same as a Status.
template <class T, int N, class Dq, class Dqd, class Dtau>
inline const JointVector<T, N>& forward_dynamics_crba(
    const Model<T, N>& model,
    Data<T, N>& data,
    const Eigen::MatrixBase<Dq>& q,
    const Eigen::MatrixBase<Dqd>& qd,
    const Eigen::MatrixBase<Dtau>& tau,
    const ExternalWrench<T>* external_wrench = nullptr) {
  detail::check_forward_dynamics_inputs(model, data, q, qd, tau, external_wrench);
  data.net_torque = tau;
  if (!detail::forward_dynamics_from_net_torque(model, data, q.derived(), qd.derived(),
                                                external_wrench))
    detail::throw_not_positive_definite();
  return data.qdd;
}

/// q̈ = M⁻¹(τ − C q̇ − g + Jᵀ w_ext), the recommended route (CRBA + Cholesky at 7 joints).
template <class T, int N, class Dq, class Dqd, class Dtau>
inline const JointVector<T, N>& forward_dynamics(
    const Model<T, N>& model,
    Data<T, N>& data,
    const Eigen::MatrixBase<Dq>& q,
    const Eigen::MatrixBase<Dqd>& qd,
    const Eigen::MatrixBase<Dtau>& tau,
    const ExternalWrench<T>* external_wrench = nullptr) {
  return forward_dynamics_crba(model, data, q, qd, tau, external_wrench);
}

/// Forward dynamics of the chain with joint friction: the motors apply τ, friction takes
/// τ_f(q̇) of it (friction.hpp sign convention), q̈ = M⁻¹(τ − τ_f(q̇) − C q̇ − g + Jᵀ w_ext).
template <class T, int N, class Dq, class Dqd, class Dtau>
inline const JointVector<T, N>& forward_dynamics(
    const Model<T, N>& model,
    Data<T, N>& data,
    const Eigen::MatrixBase<Dq>& q,
    const Eigen::MatrixBase<Dqd>& qd,
    const Eigen::MatrixBase<Dtau>& tau,
    const JointFriction<T, N>& friction,
    const ExternalWrench<T>* external_wrench = nullptr) {
  detail::check_forward_dynamics_inputs(model, data, q, qd, tau, external_wrench);
  detail::check_friction(friction, qd);
  data.net_torque = tau;
  detail::add_friction_unchecked(friction, qd.derived(), T(-1), data.net_torque);
  if (!detail::forward_dynamics_from_net_torque(model, data, q.derived(), qd.derived(),
                                                external_wrench))
    detail::throw_not_positive_definite();
  return data.qdd;
}

/// forward_dynamics without exceptions, for the control path: data.qdd holds q̈ on Status::ok and
/// zeros otherwise (Status::not_positive_definite where the throwing form throws
/// std::runtime_error).
template <class T, int N, class Dq, class Dqd, class Dtau>
[[nodiscard]] inline Status try_forward_dynamics(
    const Model<T, N>& model,
    Data<T, N>& data,
    const Eigen::MatrixBase<Dq>& q,
    const Eigen::MatrixBase<Dqd>& qd,
    const Eigen::MatrixBase<Dtau>& tau,
    const ExternalWrench<T>* external_wrench = nullptr) noexcept {
  Status s = detail::forward_dynamics_input_status(model, data, q, qd, tau, external_wrench);
  if (s == Status::ok) {
    data.net_torque = tau;
    if (!detail::forward_dynamics_from_net_torque(model, data, q.derived(), qd.derived(),
                                                  external_wrench))
      s = Status::not_positive_definite;
  }
  if (s != Status::ok) data.qdd.setZero();
  return s;
}

/// The friction form of try_forward_dynamics. A friction coefficient vector of the wrong size is
/// Status::wrong_size.
template <class T, int N, class Dq, class Dqd, class Dtau>
[[nodiscard]] inline Status try_forward_dynamics(
    const Model<T, N>& model,
    Data<T, N>& data,
    const Eigen::MatrixBase<Dq>& q,
    const Eigen::MatrixBase<Dqd>& qd,
    const Eigen::MatrixBase<Dtau>& tau,
    const JointFriction<T, N>& friction,
    const ExternalWrench<T>* external_wrench = nullptr) noexcept {
  Status s = detail::forward_dynamics_input_status(model, data, q, qd, tau, external_wrench);
  if (s == Status::ok && detail::friction_size_mismatch(friction, qd.size()) != nullptr)
    s = Status::wrong_size;
  if (s == Status::ok) {
    data.net_torque = tau;
    detail::add_friction_unchecked(friction, qd.derived(), T(-1), data.net_torque);
    if (!detail::forward_dynamics_from_net_torque(model, data, q.derived(), qd.derived(),
                                                  external_wrench))
      s = Status::not_positive_definite;
  }
  if (s != Status::ok) data.qdd.setZero();
  return s;
}

}  // namespace conga::dynamics
