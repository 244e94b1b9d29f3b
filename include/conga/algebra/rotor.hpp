#pragma once
/// Rotors: R = cos(θ/2) − sin(θ/2)(n1 e23 + n2 e31 + n3 e12) rotates by θ about the unit axis n
/// (right-handed). R and −R are the same rotation.
#include <cmath>

#include "conga/algebra/types.hpp"

namespace conga {

/// Rotation by `angle` [rad] about `axis`; the axis is normalised here (a zero axis gives the
/// identity, not NaN).
template <class T>
[[nodiscard]] Rotor<T> rotor(const T& nx, const T& ny, const T& nz, const T& angle) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T length = sqrt(nx * nx + ny * ny + nz * nz);
  if (!(length > T(0))) return Rotor<T>{{T(1), T(0), T(0), T(0)}};
  const T s = sin(T(0.5) * angle) / length;
  return Rotor<T>{{cos(T(0.5) * angle), -s * nx, -s * ny, -s * nz}};
}

/// From a unit quaternion (w, x, y, z) in Hamilton convention: e23 ↔ −i, e31 ↔ −j, e12 ↔ −k.
template <class T>
[[nodiscard]] constexpr Rotor<T> rotor_from_quaternion(const T& w, const T& x, const T& y,
                                                       const T& z) {
  return Rotor<T>{{w, -x, -y, -z}};
}

}  // namespace conga
