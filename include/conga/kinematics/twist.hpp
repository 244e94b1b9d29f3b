#pragma once
/// The map between a motor derivative (a column of the analytic Jacobian ∂M/∂q) and a twist (a
/// column of the geometric Jacobian), docs/math/kinematics.md §4.
///
/// For a moving unit motor M(t), W = Ṁ M̃ is a bivector (the spatial twist in world coordinates):
///     W = −½ (ω·(e23, e31, e12) + v₀·(e1∞, e2∞, e3∞)),
/// ω the angular velocity and v₀ the velocity of the point momentarily at the world origin, both
/// in world axes. The frame origin t moves with v = v₀ + ω × t. So the world-aligned twist is
///     [v; ω] = [−2 W_∞ + ω × t; −2 W_E],   W = Ṁ M̃,
/// and the body twist is the same two vectors in the frame's axes, Rᵀ v and Rᵀ ω. Conversely
/// Ṁ = W M. Both maps are linear in Ṁ, so a whole Jacobian converts column by column.
#include <Eigen/Core>

#include "conga/algebra/motor.hpp"
#include "conga/algebra/operations.hpp"
#include "conga/algebra/products.hpp"
#include "conga/kinematics/jacobian_frame.hpp"
#include "conga/kinematics/motor_parts.hpp"

namespace conga {

/// The twist [v; ω] (linear first) of a unit motor M moving with derivative dM, in `frame`.
template <class T>
[[nodiscard]] Eigen::Matrix<T, 6, 1> twist_from_motor_derivative(const Motor<T>& M,
                                                                 const Motor<T>& dM,
                                                                 JacobianFrame frame) {
  const MotorBivector<T> W = project<masks::motor_bivector>(dM * ~M);
  const Motor<T> Tr = M * reverse(rotor_part(M));
  const Eigen::Matrix<T, 3, 1> t(T(-2) * Tr[4], T(-2) * Tr[5], T(-2) * Tr[6]);
  const Eigen::Matrix<T, 3, 1> w(T(-2) * W[0], T(-2) * W[1], T(-2) * W[2]);
  const Eigen::Matrix<T, 3, 1> v0(T(-2) * W[3], T(-2) * W[4], T(-2) * W[5]);
  Eigen::Matrix<T, 6, 1> out;
  out.template head<3>() = v0 + w.cross(t);
  out.template tail<3>() = w;
  if (frame == JacobianFrame::body) {
    const Eigen::Matrix<T, 3, 3> Rt = detail::rotation_of(M).transpose();
    out.template head<3>() = Rt * out.template head<3>();
    out.template tail<3>() = Rt * out.template tail<3>();
  }
  return out;
}

/// The motor derivative dM of a unit motor M moving with twist [v; ω] given in `frame`.
template <class T>
[[nodiscard]] Motor<T> motor_derivative_from_twist(const Motor<T>& M,
                                                   const Eigen::Matrix<T, 6, 1>& twist,
                                                   JacobianFrame frame) {
  Eigen::Matrix<T, 3, 1> v = twist.template head<3>(), w = twist.template tail<3>();
  if (frame == JacobianFrame::body) {
    const Eigen::Matrix<T, 3, 3> R = detail::rotation_of(M);
    v = R * v;
    w = R * w;
  }
  const Motor<T> Tr = M * reverse(rotor_part(M));
  const Eigen::Matrix<T, 3, 1> t(T(-2) * Tr[4], T(-2) * Tr[5], T(-2) * Tr[6]);
  const Eigen::Matrix<T, 3, 1> v0 = v - w.cross(t);
  const MotorBivector<T> W{{T(-0.5) * w[0], T(-0.5) * w[1], T(-0.5) * w[2], T(-0.5) * v0[0],
                            T(-0.5) * v0[1], T(-0.5) * v0[2]}};
  return W * M;
}

/// A geometric Jacobian 6×N from an analytic one 8×N (column by column, as above).
template <class T, int N>
[[nodiscard]] Eigen::Matrix<T, 6, N> geometric_from_motor_jacobian(
    const Motor<T>& M, const Eigen::Matrix<T, 8, N>& J_m_q, JacobianFrame frame) {
  Eigen::Matrix<T, 6, N> out(6, J_m_q.cols());
  for (Eigen::Index i = 0; i < J_m_q.cols(); ++i) {
    Motor<T> dM;
    for (int k = 0; k < 8; ++k) dM[k] = J_m_q(k, i);
    out.col(i) = twist_from_motor_derivative(M, dM, frame);
  }
  return out;
}

/// An analytic Jacobian 8×N from a geometric one 6×N.
template <class T, int N>
[[nodiscard]] Eigen::Matrix<T, 8, N> motor_from_geometric_jacobian(
    const Motor<T>& M, const Eigen::Matrix<T, 6, N>& J_twist_q, JacobianFrame frame) {
  Eigen::Matrix<T, 8, N> out(8, J_twist_q.cols());
  for (Eigen::Index i = 0; i < J_twist_q.cols(); ++i) {
    const Motor<T> dM =
        motor_derivative_from_twist(M, Eigen::Matrix<T, 6, 1>(J_twist_q.col(i)), frame);
    for (int k = 0; k < 8; ++k) out(k, i) = dM[k];
  }
  return out;
}

}  // namespace conga
