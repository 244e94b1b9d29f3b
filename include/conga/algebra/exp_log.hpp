#pragma once
/// Motor exponential and logarithm (paper eq. 3), in two charts, with analytic Jacobians.
///
/// - Screw chart: M = exp(B) for a motor bivector B = β + t e∞ (β = b23 e23 + b31 e31 + b12 e12,
///   t e∞ = t1 e1∞ + t2 e2∞ + t3 e3∞). This is the true exponential: exp(½ log M)² = M.
/// - Decoupled chart: M = exp(B_t) exp(B_r) = (1 + τ·e∞) exp(β), B = {β, τ}: the rotation about
///   the origin, then the translation t = −2τ. exp_decoupled(½ log_decoupled M) has half the
///   rotation angle and half the translation: the "absolute pose" midpoint of the dual-quaternion
///   cooperative dual-task space.
///
/// Both are exact and smooth at the identity and at every small angle (series, no 0/0), and the
/// logarithms are defined on all 8 coefficients (off the unit manifold too): log(λ(1 + εμ)M) =
/// log(M) for every λ ≠ 0 and μ (ε = e123∞), so they normalise implicitly and their Jacobians
/// annihilate M and εM. Hemisphere: the log of a motor with negative scalar part is taken of −M
/// (the same motion), so |β| ≤ π/2 (half the rotation angle); exp(log M) = ±M and
/// log(−M) = log(M) except at scalar part exactly 0 (rotation by π), where M itself is used.
/// log(exp B) = B for |β| < π/2, i.e. for rotation angles below π.
///
/// Units: β is half the rotation angle [rad] times the negated unit axis (R = exp(β) =
/// cos|β| − sin|β| n·(e23, e31, e12) rotates by 2|β| about n); t and τ are lengths.
/// Non-finite input gives non-finite output (nothing is thrown); a motor whose rotor part is zero
/// has no logarithm: std::domain_error. Derivations: docs/math/exp_log.md.
#include <type_traits>

#include "conga/algebra/detail/motor_exp_log.hpp"
#include "conga/algebra/jacobian.hpp"
#include "conga/algebra/operations.hpp"
#include "conga/algebra/types.hpp"

namespace conga {

/// Screw exponential exp(B); J_m_b (8×6) = ∂M/∂B, columns {e23, e31, e12, e1∞, e2∞, e3∞}.
template <class T>
[[nodiscard]] Motor<T> exp(const MotorBivector<T>& B, Jacobian<T, 8, 6>* J_m_b = nullptr) {
  return Motor<T>(detail::exp_screw(B.c, J_m_b));
}

/// Screw logarithm: the HALF-ANGLE bivector B with M = exp(B) (not the twist θ·axis): a rotation
/// by θ about the unit axis n gives the rotation part β = −(θ/2)·n on (e23, e31, e12), so
/// |β| = θ/2, and a pure translation by t gives (e1∞, e2∞, e3∞) = −t/2. The twist that moves by
/// M in unit time is 2·log(M). Hemisphere: scalar part ≥ 0. J_b_m (6×8) = ∂B/∂M.
template <class T>
[[nodiscard]] MotorBivector<T> log(const Motor<T>& M, Jacobian<T, 6, 8>* J_b_m = nullptr) {
  return MotorBivector<T>(detail::log_screw(M.c, J_b_m));
}

/// Decoupled exponential exp(B_t) exp(B_r): rotor exp(β) first, then the translator 1 + τ·e∞.
template <class T>
[[nodiscard]] Motor<T> exp_decoupled(const MotorBivector<T>& B,
                                     Jacobian<T, 8, 6>* J_m_b = nullptr) {
  return Motor<T>(detail::exp_decoupled(B.c, J_m_b));
}

/// Decoupled logarithm: β = log of the rotor part (same hemisphere rule), τ = e∞ part of M R̃.
template <class T>
[[nodiscard]] MotorBivector<T> log_decoupled(const Motor<T>& M,
                                             Jacobian<T, 6, 8>* J_b_m = nullptr) {
  return MotorBivector<T>(detail::log_decoupled(M.c, J_b_m));
}

/// J_exp = ∂exp(B)/∂B (8×6), the paper's J_{B→M} of eq. 10.
template <class T>
[[nodiscard]] Jacobian<T, 8, 6> jacobian_exp(const MotorBivector<T>& B) {
  Jacobian<T, 8, 6> J;
  (void)detail::exp_screw(B.c, &J);
  return J;
}
/// J_log = ∂log(M)/∂M (6×8), the paper's J_{M→B} of eq. 10.
template <class T>
[[nodiscard]] Jacobian<T, 6, 8> jacobian_log(const Motor<T>& M) {
  Jacobian<T, 6, 8> J;
  (void)detail::log_screw(M.c, &J);
  return J;
}
template <class T>
[[nodiscard]] Jacobian<T, 8, 6> jacobian_exp_decoupled(const MotorBivector<T>& B) {
  Jacobian<T, 8, 6> J;
  (void)detail::exp_decoupled(B.c, &J);
  return J;
}
template <class T>
[[nodiscard]] Jacobian<T, 6, 8> jacobian_log_decoupled(const Motor<T>& M) {
  Jacobian<T, 6, 8> J;
  (void)detail::log_decoupled(M.c, &J);
  return J;
}

/// M^α = exp(α log M) in the screw chart, and J_out_m (8×8) = ∂M^α/∂M = α J_exp(α log M) J_log(M).
/// motor_power(M, ½) is the half motor M_{r/2} of paper eq. 8 (motor_power(M, ½)² = ±M) and
/// J_out_m is the product J_{B→M} ½ J_{M→B} of eq. 10.
template <class T>
[[nodiscard]] Motor<T> motor_power(const Motor<T>& M,
                                   const std::type_identity_t<T>& alpha,
                                   Jacobian<T, 8, 8>* J_out_m = nullptr) {
  return Motor<T>(detail::power_screw(M.c, alpha, J_out_m));
}
/// exp_decoupled(α log_decoupled M): rotation by α times the angle (same axis through the
/// origin), then α times the translation. α = ½ gives the DQ-CDTS absolute-pose half motor.
template <class T>
[[nodiscard]] Motor<T> motor_power_decoupled(const Motor<T>& M,
                                             const std::type_identity_t<T>& alpha,
                                             Jacobian<T, 8, 8>* J_out_m = nullptr) {
  return Motor<T>(detail::power_decoupled(M.c, alpha, J_out_m));
}

/// Screw interpolation M1 (M̃1 M2)^α: M1 at α = 0, ±M2 at α = 1, constant-twist motion between.
/// M1 must be a unit motor.
template <class T>
[[nodiscard]] Motor<T> interpolate(const Motor<T>& M1,
                                   const Motor<T>& M2,
                                   const std::type_identity_t<T>& alpha) {
  const Motor<T> relative = reverse(M1) * M2;
  return Motor<T>(M1 * motor_power(relative, alpha));
}
/// Decoupled interpolation M1 (M̃1 M2)^α with the decoupled power.
template <class T>
[[nodiscard]] Motor<T> interpolate_decoupled(const Motor<T>& M1,
                                             const Motor<T>& M2,
                                             const std::type_identity_t<T>& alpha) {
  const Motor<T> relative = reverse(M1) * M2;
  return Motor<T>(M1 * motor_power_decoupled(relative, alpha));
}

}  // namespace conga
