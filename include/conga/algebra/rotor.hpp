#pragma once
/// Rotors: R = cos(θ/2) − sin(θ/2)(n1 e23 + n2 e31 + n3 e12) rotates by θ about the unit axis n
/// (right-handed). R and −R are the same rotation.
#include <cmath>

#include "conga/algebra/detail/scaled_norm.hpp"
#include "conga/algebra/types.hpp"

namespace conga {

/// Rotation by `angle` [rad] about `axis`; the axis is normalised here, at any finite length
/// (its length is taken as std::hypot does, so 1e200 and 1e-200 are as good as 1). An exactly
/// zero axis gives the identity (documented, no NaN); a non-finite axis or angle gives NaN.
template <class T>
[[nodiscard]] Rotor<T> rotor(const T& nx, const T& ny, const T& nz, const T& angle) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T length2 = nx * nx + ny * ny + nz * nz;
  // Inside the safe range the squares lose nothing (and results stay bit for bit what they
  // were); outside, the length is taken after scaling (detail::kSquaresLow, scaled_norm).
  if (detail::squares_in_range(length2)) {
    const T s = sin(T(0.5) * angle) / sqrt(length2);
    return Rotor<T>{{cos(T(0.5) * angle), -s * nx, -s * ny, -s * nz}};
  }
  const T axis[3] = {nx, ny, nz};
  const T length = detail::scaled_norm(axis, 3);
  if (length == T(0)) return Rotor<T>{{T(1), T(0), T(0), T(0)}};
  // n/|n| ≤ 1 whatever the scale, while sin/|n| would underflow at |n| = 1e200.
  const T s = sin(T(0.5) * angle);
  return Rotor<T>{
      {cos(T(0.5) * angle), -s * (nx / length), -s * (ny / length), -s * (nz / length)}};
}

/// From a unit quaternion (w, x, y, z) in Hamilton convention: e23 ↔ −i, e31 ↔ −j, e12 ↔ −k.
template <class T>
[[nodiscard]] constexpr Rotor<T> rotor_from_quaternion(const T& w,
                                                       const T& x,
                                                       const T& y,
                                                       const T& z) {
  return Rotor<T>{{w, -x, -y, -z}};
}

}  // namespace conga
