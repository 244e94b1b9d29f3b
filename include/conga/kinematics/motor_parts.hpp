#pragma once
/// Rotation matrix and translation vector of a unit motor, written out for the kinematics hot
/// paths (no Eigen/Geometry, works for any scalar type).
#include <Eigen/Core>

#include "conga/algebra/motor.hpp"
#include "conga/algebra/operations.hpp"
#include "conga/algebra/products.hpp"
#include "conga/kinematics/detail/inline.hpp"

namespace conga::detail {

/// R of M = T R as a 3×3 matrix (the motor ↔ quaternion map: w = m0, (x, y, z) = −(m1, m2, m3)).
template <class T>
CONGA_KINEMATICS_ALWAYS_INLINE Eigen::Matrix<T, 3, 3> rotation_of(const Motor<T>& M) {
  const T w = M[0], x = -M[1], y = -M[2], z = -M[3];
  Eigen::Matrix<T, 3, 3> R;
  R << T(1) - T(2) * (y * y + z * z), T(2) * (x * y - w * z), T(2) * (x * z + w * y),
      T(2) * (x * y + w * z), T(1) - T(2) * (x * x + z * z), T(2) * (y * z - w * x),
      T(2) * (x * z - w * y), T(2) * (y * z + w * x), T(1) - T(2) * (x * x + y * y);
  return R;
}

/// t of M = T(t) R. With M = T R, T = 1 − ½ t e∞ and R̃R = 1, t = −2 (M R̃)_∞; written out
/// (the dual-quaternion form t = 2 d r*), this is
///   t = −2 (m7 (m1, m2, m3) + m0 (m4, m5, m6) + (m4, m5, m6) × (m1, m2, m3)).
template <class T>
CONGA_KINEMATICS_ALWAYS_INLINE Eigen::Matrix<T, 3, 1> translation_of(const Motor<T>& M) {
  return {T(-2) * (M[7] * M[1] + M[0] * M[4] + M[5] * M[3] - M[6] * M[2]),
          T(-2) * (M[7] * M[2] + M[0] * M[5] + M[6] * M[1] - M[4] * M[3]),
          T(-2) * (M[7] * M[3] + M[0] * M[6] + M[4] * M[2] - M[5] * M[1])};
}

/// A rotor as a motor.
template <class T>
Motor<T> motor_from(const Rotor<T>& R) {
  return Motor<T>{{R[0], R[1], R[2], R[3], T(0), T(0), T(0), T(0)}};
}

}  // namespace conga::detail
