#pragma once
/// Rotation matrix and translation vector of a unit motor, written out for the kinematics hot
/// paths (no Eigen/Geometry, works for any scalar type).
#include <Eigen/Core>

#include "conga/algebra/motor.hpp"
#include "conga/algebra/operations.hpp"
#include "conga/algebra/products.hpp"

namespace conga::kinematics_detail {

/// R of M = T R as a 3×3 matrix (the motor ↔ quaternion map: w = m0, (x, y, z) = −(m1, m2, m3)).
template <class T>
Eigen::Matrix<T, 3, 3> rotation_of(const Motor<T>& M) {
  const T w = M[0], x = -M[1], y = -M[2], z = -M[3];
  Eigen::Matrix<T, 3, 3> R;
  R << T(1) - T(2) * (y * y + z * z), T(2) * (x * y - w * z), T(2) * (x * z + w * y),
      T(2) * (x * y + w * z), T(1) - T(2) * (x * x + z * z), T(2) * (y * z - w * x),
      T(2) * (x * z - w * y), T(2) * (y * z + w * x), T(1) - T(2) * (x * x + y * y);
  return R;
}

/// t of M = T(t) R.
template <class T>
Eigen::Matrix<T, 3, 1> translation_of(const Motor<T>& M) {
  // M = T R with T = 1 − ½ t e∞, so M R̃ = T (rotor part has unit norm): t = −2 (M R̃)_∞.
  const Motor<T> Tr = M * reverse(rotor_part(M));
  return {T(-2) * Tr[4], T(-2) * Tr[5], T(-2) * Tr[6]};
}

/// A rotor as a motor.
template <class T>
Motor<T> motor_from(const Rotor<T>& R) {
  return Motor<T>{{R[0], R[1], R[2], R[3], T(0), T(0), T(0), T(0)}};
}

}  // namespace conga::kinematics_detail
