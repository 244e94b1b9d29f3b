#pragma once
/// Motors: rigid-body motions M = T R (rotate by R, then translate by T).
///
/// Coefficients {1, e23, e31, e12, e1∞, e2∞, e3∞, e123∞}. A unit motor satisfies M M̃ = 1, i.e.
/// its rotor part has norm 1 and m0 m7 − (m1 m4 + m2 m5 + m3 m6) = 0. M and −M are the same
/// motion. Composition is the geometric product: (M1 M2) X (M1 M2)~ applies M2 first.
#include <array>
#include <cmath>
#include <cstddef>

#include "conga/algebra/detail/scaled_norm.hpp"
#include "conga/algebra/operations.hpp"
#include "conga/algebra/rotor.hpp"
#include "conga/algebra/translator.hpp"

namespace conga {

template <class T>
[[nodiscard]] constexpr Motor<T> identity_motor() {
  return Motor<T>{{T(1), T(0), T(0), T(0), T(0), T(0), T(0), T(0)}};
}

/// M = T(t) R.
template <class T>
[[nodiscard]] constexpr Motor<T> motor(const Rotor<T>& R, const T& tx, const T& ty, const T& tz) {
  return translator(tx, ty, tz) * R;
}
template <class T>
[[nodiscard]] constexpr Motor<T> motor(const Rotor<T>& R, const std::array<T, 3>& t) {
  return motor(R, t[0], t[1], t[2]);
}
/// Rotation by `angle` about `axis` through the origin, then translation by t.
template <class T>
[[nodiscard]] Motor<T> motor(const std::array<T, 3>& axis,
                             const T& angle,
                             const std::array<T, 3>& t) {
  return motor(rotor(axis[0], axis[1], axis[2], angle), t);
}

/// The rotor part {1, e23, e31, e12}.
template <class T>
[[nodiscard]] constexpr Rotor<T> rotor_part(const Motor<T>& M) {
  return Rotor<T>{{M[0], M[1], M[2], M[3]}};
}

/// The translation t of M = T(t) R: T = M R̃ for a unit motor, t = −2 (e∞ part of M R̃).
template <class T>
[[nodiscard]] constexpr std::array<T, 3> translation(const Motor<T>& M) {
  const Motor<T> t = M * reverse(rotor_part(M));
  return {T(-2) * t[4], T(-2) * t[5], T(-2) * t[6]};
}

namespace detail {
/// The closest unit motor to m, given a2 = |rotor part|² > 0 (see normalized).
template <class T>
[[nodiscard]] Motor<T> normalize_motor(const std::array<T, 8>& m, const T& a2) {
  using std::sqrt;
  const T k = (m[0] * m[7] - m[1] * m[4] - m[2] * m[5] - m[3] * m[6]) / a2;
  const T inv = T(1) / sqrt(a2);
  return Motor<T>{{m[0] * inv, m[1] * inv, m[2] * inv, m[3] * inv, (m[4] + k * m[1]) * inv,
                   (m[5] + k * m[2]) * inv, (m[6] + k * m[3]) * inv, (m[7] - k * m[0]) * inv}};
}
}  // namespace detail

/// Closest unit motor: the rotor part scaled to norm 1, and the component of the dual part that
/// breaks M M̃ = 1 removed. Scale-invariant: normalized(sM) = normalized(M) for every s > 0 that
/// keeps sM finite (M is first divided by its rotor part's largest coefficient, so nothing is
/// squared at 1e-300 or 1e160). An exactly zero rotor part gives the identity (documented
/// fallback, no NaN); non-finite coefficients give NaN.
template <class T>
[[nodiscard]] Motor<T> normalized(const Motor<T>& M) {
  using std::sqrt;
  const T a2 = M[0] * M[0] + M[1] * M[1] + M[2] * M[2] + M[3] * M[3];
  // Inside the safe range the squares lose nothing (and results stay bit for bit what they
  // were); outside, divide by the largest rotor coefficient first (detail::kSquaresLow).
  if (detail::squares_in_range(a2)) return detail::normalize_motor(M.c, a2);
  const T scale = detail::max_abs(M.c.data(), 4);
  if (scale == T(0)) return identity_motor<T>();
  std::array<T, 8> m;
  for (std::size_t i = 0; i < 8; ++i) m[i] = M.c[i] / scale;
  return detail::normalize_motor(m, m[0] * m[0] + m[1] * m[1] + m[2] * m[2] + m[3] * m[3]);
}

/// Unit dual quaternion x = r + ε d with Hamilton quaternions r, d stored (w, x, y, z, w, x, y, z).
/// The isomorphism: e23 ↔ −i, e31 ↔ −j, e12 ↔ −k, e123∞ ↔ −ε.
template <class T>
[[nodiscard]] constexpr std::array<T, 8> to_dual_quaternion(const Motor<T>& M) {
  return {M[0], -M[1], -M[2], -M[3], -M[7], -M[4], -M[5], -M[6]};
}
template <class T>
[[nodiscard]] constexpr Motor<T> motor_from_dual_quaternion(const std::array<T, 8>& x) {
  return Motor<T>{{x[0], -x[1], -x[2], -x[3], -x[5], -x[6], -x[7], -x[4]}};
}

}  // namespace conga
