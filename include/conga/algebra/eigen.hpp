#pragma once
/// Interop with Eigen: coefficient vectors as Eigen maps, Jacobians as Eigen matrices, motors to
/// and from 4×4 matrices, Eigen::Isometry3 and quaternion + translation.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "conga/algebra/jacobian.hpp"
#include "conga/algebra/motor.hpp"
#include "conga/algebra/point.hpp"

namespace conga {

/// The coefficients of a multivector as a writable Eigen column vector (no copy).
template <class T, Mask M>
[[nodiscard]] Eigen::Map<Eigen::Matrix<T, Multivector<T, M>::size, 1>> as_eigen(
    Multivector<T, M>& mv) {
  return Eigen::Map<Eigen::Matrix<T, Multivector<T, M>::size, 1>>(mv.c.data());
}
template <class T, Mask M>
[[nodiscard]] Eigen::Map<const Eigen::Matrix<T, Multivector<T, M>::size, 1>> as_eigen(
    const Multivector<T, M>& mv) {
  return Eigen::Map<const Eigen::Matrix<T, Multivector<T, M>::size, 1>>(mv.c.data());
}
/// A multivector from an Eigen vector of its coefficients.
template <class MV, class Derived>
[[nodiscard]] MV from_eigen(const Eigen::MatrixBase<Derived>& v) {
  MV out;
  for (int i = 0; i < MV::size; ++i) out.c[static_cast<std::size_t>(i)] = v(i);
  return out;
}

/// A core Jacobian as an Eigen matrix (copy; the core type is row-major).
template <class T, int R, int C>
[[nodiscard]] Eigen::Matrix<T, R, C> to_eigen(const Jacobian<T, R, C>& J) {
  return Eigen::Map<const Eigen::Matrix<T, R, C, (C == 1 ? Eigen::ColMajor : Eigen::RowMajor)>>(
      J.data.data());
}

/// Rotation matrix of a unit rotor.
template <class T>
[[nodiscard]] Eigen::Matrix<T, 3, 3> rotation_matrix(const Rotor<T>& R) {
  return Eigen::Quaternion<T>(R[0], -R[1], -R[2], -R[3]).toRotationMatrix();
}
template <class T>
[[nodiscard]] Eigen::Quaternion<T> to_quaternion(const Motor<T>& M) {
  return Eigen::Quaternion<T>(M[0], -M[1], -M[2], -M[3]);
}
template <class T>
[[nodiscard]] Eigen::Matrix<T, 3, 1> translation_vector(const Motor<T>& M) {
  const auto t = translation(M);
  return {t[0], t[1], t[2]};
}

template <class T>
[[nodiscard]] Motor<T> motor_from_quaternion_translation(const Eigen::Quaternion<T>& q,
                                                         const Eigen::Matrix<T, 3, 1>& t) {
  return motor(rotor_from_quaternion(q.w(), q.x(), q.y(), q.z()), t[0], t[1], t[2]);
}
template <class T>
[[nodiscard]] Motor<T> motor_from_isometry(const Eigen::Transform<T, 3, Eigen::Isometry>& X) {
  const Eigen::Quaternion<T> q(X.linear());
  return motor_from_quaternion_translation(q, Eigen::Matrix<T, 3, 1>(X.translation()));
}
/// From a 4×4 homogeneous matrix whose upper-left block is a rotation.
template <class T>
[[nodiscard]] Motor<T> motor_from_matrix(const Eigen::Matrix<T, 4, 4>& H) {
  const Eigen::Quaternion<T> q(Eigen::Matrix<T, 3, 3>(H.template topLeftCorner<3, 3>()));
  return motor_from_quaternion_translation(
      q, Eigen::Matrix<T, 3, 1>(H.template topRightCorner<3, 1>()));
}

template <class T>
[[nodiscard]] Eigen::Transform<T, 3, Eigen::Isometry> to_isometry(const Motor<T>& M) {
  Eigen::Transform<T, 3, Eigen::Isometry> X = Eigen::Transform<T, 3, Eigen::Isometry>::Identity();
  X.linear() = rotation_matrix(rotor_part(M));
  X.translation() = translation_vector(M);
  return X;
}
template <class T>
[[nodiscard]] Eigen::Matrix<T, 4, 4> to_matrix(const Motor<T>& M) {
  return to_isometry(M).matrix();
}

/// A Euclidean position as a conformal point and back.
template <class T>
[[nodiscard]] Point<T> point(const Eigen::Matrix<T, 3, 1>& p) {
  return point(p[0], p[1], p[2]);
}
template <class T>
[[nodiscard]] Eigen::Matrix<T, 3, 1> position_vector(const Point<T>& X) {
  const auto p = position(X);
  return {p[0], p[1], p[2]};
}

}  // namespace conga
