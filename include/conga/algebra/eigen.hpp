#pragma once
/// Interop with Eigen: coefficient vectors as Eigen maps, Jacobians as Eigen matrices, motors to
/// and from 4×4 matrices, Eigen::Isometry3 and quaternion + translation.
#include <stdexcept>
#include <string>
#include <type_traits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "conga/algebra/exp_log.hpp"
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

// ---- Jacobians into Eigen matrices or blocks (conventions §3) ----------------------------------
// The exp/log family computes its Jacobian in the core's row-major conga::Jacobian; these
// overloads write the same values (bit for bit) into any Eigen matrix or block (unit inner
// stride) of the right size, e.g. a block of rows of a stacked Jacobian. Compile-time sizes that
// differ do not compile; run-time sizes that differ throw std::invalid_argument before anything
// is written.

namespace detail {
template <class T, int R, int C, class Derived>
void write_jacobian(const Jacobian<T, R, C>& J,
                    const Eigen::MatrixBase<Derived>& out_in,
                    const char* who) {
  static_assert(std::is_same_v<typename Derived::Scalar, T>,
                "the Jacobian block must have the operand's scalar type");
  static_assert(
      (Derived::RowsAtCompileTime == Eigen::Dynamic || Derived::RowsAtCompileTime == R) &&
          (Derived::ColsAtCompileTime == Eigen::Dynamic || Derived::ColsAtCompileTime == C),
      "the Jacobian block has the wrong size");
  if (out_in.rows() != R || out_in.cols() != C)
    throw std::invalid_argument(std::string("conga::") + who + ": the Jacobian block is " +
                                std::to_string(out_in.rows()) + "x" +
                                std::to_string(out_in.cols()) + ", expected " + std::to_string(R) +
                                "x" + std::to_string(C));
  // Eigen's idiom for an expression given as an output.
  Eigen::MatrixBase<Derived>& out = const_cast<Eigen::MatrixBase<Derived>&>(out_in);
  for (int c = 0; c < C; ++c)
    for (int r = 0; r < R; ++r) out(r, c) = J(r, c);
}
}  // namespace detail

/// exp(B) and ∂M/∂B (8×6) written into J_m_b.
template <class T, class Derived>
[[nodiscard]] Motor<T> exp(const MotorBivector<T>& B, const Eigen::MatrixBase<Derived>& J_m_b) {
  Jacobian<T, 8, 6> J;
  const Motor<T> M = exp(B, &J);
  detail::write_jacobian(J, J_m_b, "exp");
  return M;
}
/// log(M) and ∂B/∂M (6×8) written into J_b_m.
template <class T, class Derived>
[[nodiscard]] MotorBivector<T> log(const Motor<T>& M, const Eigen::MatrixBase<Derived>& J_b_m) {
  Jacobian<T, 6, 8> J;
  const MotorBivector<T> B = log(M, &J);
  detail::write_jacobian(J, J_b_m, "log");
  return B;
}
template <class T, class Derived>
[[nodiscard]] Motor<T> exp_decoupled(const MotorBivector<T>& B,
                                     const Eigen::MatrixBase<Derived>& J_m_b) {
  Jacobian<T, 8, 6> J;
  const Motor<T> M = exp_decoupled(B, &J);
  detail::write_jacobian(J, J_m_b, "exp_decoupled");
  return M;
}
template <class T, class Derived>
[[nodiscard]] MotorBivector<T> log_decoupled(const Motor<T>& M,
                                             const Eigen::MatrixBase<Derived>& J_b_m) {
  Jacobian<T, 6, 8> J;
  const MotorBivector<T> B = log_decoupled(M, &J);
  detail::write_jacobian(J, J_b_m, "log_decoupled");
  return B;
}
/// M^α and ∂M^α/∂M (8×8) written into J_out_m.
template <class T, class Derived>
[[nodiscard]] Motor<T> motor_power(const Motor<T>& M,
                                   const std::type_identity_t<T>& alpha,
                                   const Eigen::MatrixBase<Derived>& J_out_m) {
  Jacobian<T, 8, 8> J;
  const Motor<T> P = motor_power(M, alpha, &J);
  detail::write_jacobian(J, J_out_m, "motor_power");
  return P;
}
template <class T, class Derived>
[[nodiscard]] Motor<T> motor_power_decoupled(const Motor<T>& M,
                                             const std::type_identity_t<T>& alpha,
                                             const Eigen::MatrixBase<Derived>& J_out_m) {
  Jacobian<T, 8, 8> J;
  const Motor<T> P = motor_power_decoupled(M, alpha, &J);
  detail::write_jacobian(J, J_out_m, "motor_power_decoupled");
  return P;
}

}  // namespace conga
