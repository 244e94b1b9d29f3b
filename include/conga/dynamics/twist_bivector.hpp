#pragma once
/// Twists as motor-algebra bivectors and wrenches as their duals (docs/math/dynamics.md §2).
///
/// The dynamics algorithms keep spatial vectors as (angular, linear) pairs of 3-vectors — the
/// cheapest form to compute with. This header is the exact dictionary to the algebra:
///  - a twist (ω, v₀) — angular velocity and velocity of the point at the frame's origin — IS the
///    bivector Ξ = ω1 e23 + ω2 e31 + ω3 e12 + v₀1 e1∞ + v₀2 e2∞ + v₀3 e3∞, the generator of the
///    motion: a frame moving with spatial twist Ξ has Ṁ = −½ Ξ M (so a joint's screw in the
///    kinematics module, ∂M/∂q · M̃, is −½ Ξ of its unit-rate twist). Motors act on twists by the
///    sandwich M Ξ M̃ (the adjoint: ω' = R ω, v₀' = R v₀ + t × R ω).
///  - a wrench (f, n) — force and moment about the origin — is an element of the dual space of
///    twists, W = n1 e23 + n2 e31 + n3 e12 + f1 e01 + f2 e02 + f3 e03 (e0i = e0 ∧ ei), read modulo
///    e_i∞ bivectors, which pair to zero with every twist. The pairing is the scalar part of the
///    geometric product: power P = f·v₀ + n·ω = −⟨Ξ W⟩. Motors act by the sandwich followed by
///    dropping the e_i∞ part, which is the usual law n' = R n + t × R f, f' = R f.
/// The 6-vectors here use the team's row order [linear; angular]. This header includes the
/// algebra; the algorithm headers do not need it.
#include "conga/algebra/operations.hpp"
#include "conga/algebra/products.hpp"
#include "conga/algebra/types.hpp"
#include "conga/dynamics/types.hpp"

namespace conga::dynamics {

namespace masks {
using namespace conga::blade;
/// Blades of a wrench: {e23, e31, e12, e01, e02, e03} (storage order).
inline constexpr Mask wrench = bit(e23) | bit(e31) | bit(e12) | bit(e01) | bit(e02) | bit(e03);
}  // namespace masks

/// A wrench in the algebra: moment on {e23, e31, e12}, force on {e01, e02, e03}.
template <class T>
using WrenchBivector = Multivector<T, masks::wrench>;

/// Ξ of twist [v₀; ω] (linear first), coefficients {e23, e31, e12, e1∞, e2∞, e3∞} = (ω, v₀).
template <class T>
[[nodiscard]] MotorBivector<T> twist_to_bivector(const Vector6<T>& twist) {
  MotorBivector<T> B;
  for (int k = 0; k < 3; ++k) {
    B[k] = twist[3 + k];
    B[3 + k] = twist[k];
  }
  return B;
}

/// [v₀; ω] from Ξ.
template <class T>
[[nodiscard]] Vector6<T> bivector_to_twist(const MotorBivector<T>& B) {
  Vector6<T> twist;
  for (int k = 0; k < 3; ++k) {
    twist[3 + k] = B[k];
    twist[k] = B[3 + k];
  }
  return twist;
}

/// W of wrench [f; n] (linear first).
template <class T>
[[nodiscard]] WrenchBivector<T> wrench_to_bivector(const Vector6<T>& wrench) {
  WrenchBivector<T> W;
  for (int k = 0; k < 3; ++k) {
    W[k] = wrench[3 + k];
    W[3 + k] = wrench[k];
  }
  return W;
}

/// [f; n] from W.
template <class T>
[[nodiscard]] Vector6<T> bivector_to_wrench(const WrenchBivector<T>& W) {
  Vector6<T> wrench;
  for (int k = 0; k < 3; ++k) {
    wrench[3 + k] = W[k];
    wrench[k] = W[3 + k];
  }
  return wrench;
}

/// Twist seen from the frame in which M is expressed: M Ξ M̃ (M a unit motor).
template <class T>
[[nodiscard]] MotorBivector<T> transform_twist(const Motor<T>& M, const MotorBivector<T>& twist) {
  return project<conga::masks::motor_bivector>(M * twist * reverse(M));
}

/// Wrench seen from the frame in which M is expressed: M W M̃ with the e_i∞ part dropped.
template <class T>
[[nodiscard]] WrenchBivector<T> transform_wrench(const Motor<T>& M,
                                                 const WrenchBivector<T>& wrench) {
  return project<masks::wrench>(M * wrench * reverse(M));
}

/// The spatial twist of a motion M(t) from its rate Ṁ: Ξ = −2 Ṁ M̃ (a pure bivector for a unit
/// motor path). `motor_rate` holds Ṁ in motor coefficient order.
template <class T>
[[nodiscard]] MotorBivector<T> spatial_twist_bivector(const Motor<T>& motor,
                                                      const Motor<T>& motor_rate) {
  const Motor<T> P = motor_rate * reverse(motor);
  MotorBivector<T> B;
  for (int k = 0; k < 6; ++k) B[k] = T(-2) * P[1 + k];
  return B;
}

/// Power of wrench W on twist Ξ, −⟨Ξ W⟩ = f·v₀ + n·ω [W], computed in the algebra.
template <class T>
[[nodiscard]] T power(const MotorBivector<T>& twist, const WrenchBivector<T>& wrench) {
  const Scalar<T> s = grade<0>(twist * wrench);
  return -s[0];
}

}  // namespace conga::dynamics
