#pragma once
/// Small type vocabulary shared by the dynamics headers.
///
/// Every algorithm is templated on the scalar `T` (double, float, ceres::Jet) and on the joint
/// count `N`: a positive `N` is the fixed-size fast path (all storage in `std::array` and
/// fixed-size Eigen objects, nothing on the heap), `N == Eigen::Dynamic` the run-time sized
/// variant (storage sized once, when the model or the workspace is built).
#include <Eigen/Core>
#include <array>
#include <type_traits>
#include <vector>

#include "conga/kinematics/per_joint.hpp"

namespace conga::dynamics {

template <class T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;
template <class T>
using Vector6 = Eigen::Matrix<T, 6, 1>;
template <class T>
using Matrix6 = Eigen::Matrix<T, 6, 6>;

/// Joint-space vector (q, q̇, q̈, τ) of a chain with N joints.
template <class T, int N>
using JointVector = Eigen::Matrix<T, N, 1>;
/// Joint-space matrix (the mass matrix) of a chain with N joints.
template <class T, int N>
using JointMatrix = Eigen::Matrix<T, N, N>;

/// One entry per body, i.e. per moving joint (body i is the link joint i moves): the same
/// container as the kinematics' `PerJoint`, named for what the dynamics index by.
template <class X, int N>
using PerBody = PerJoint<X, N>;

namespace detail {
/// a × b written out: Eigen's cross() is fine for double but this keeps Jet code lean.
template <class T>
[[gnu::always_inline]] inline Vector3<T> cross(const Vector3<T>& a, const Vector3<T>& b) {
  return Vector3<T>(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
                    a.x() * b.y() - a.y() * b.x());
}
/// R v, R^T v and A B written out. Eigen vectorises 3×3 products with 2-wide packets plus a
/// scalar tail and a shuffle per column; on the dynamics hot paths the plain scalar form compiles
/// to about half the instructions. Always inlined: g++'s inliner otherwise leaves some of these
/// calls out of line in a large unit (in the benchmark that also builds the CRBA, the RNEA's
/// nonlinear-effects sweep took 471 instead of 351 ns).
template <class T>
[[gnu::always_inline]] inline Vector3<T> rotate(const Matrix3<T>& R, const Vector3<T>& v) {
  return Vector3<T>(R(0, 0) * v[0] + R(0, 1) * v[1] + R(0, 2) * v[2],
                    R(1, 0) * v[0] + R(1, 1) * v[1] + R(1, 2) * v[2],
                    R(2, 0) * v[0] + R(2, 1) * v[1] + R(2, 2) * v[2]);
}
template <class T>
[[gnu::always_inline]] inline Vector3<T> rotate_transpose(const Matrix3<T>& R,
                                                          const Vector3<T>& v) {
  return Vector3<T>(R(0, 0) * v[0] + R(1, 0) * v[1] + R(2, 0) * v[2],
                    R(0, 1) * v[0] + R(1, 1) * v[1] + R(2, 1) * v[2],
                    R(0, 2) * v[0] + R(1, 2) * v[1] + R(2, 2) * v[2]);
}
template <class T>
[[gnu::always_inline]] inline Matrix3<T> multiply(const Matrix3<T>& A, const Matrix3<T>& B) {
  Matrix3<T> C;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) C(r, c) = A(r, 0) * B(0, c) + A(r, 1) * B(1, c) + A(r, 2) * B(2, c);
  return C;
}
/// I v for a symmetric I (all nine entries stored).
template <class T>
inline Vector3<T> symmetric_times(const Matrix3<T>& I, const Vector3<T>& v) {
  return rotate(I, v);
}

/// [a]×, the matrix with [a]× b = a × b.
template <class T>
inline Matrix3<T> skew(const Vector3<T>& a) {
  Matrix3<T> S;
  S << T(0), -a.z(), a.y(), a.z(), T(0), -a.x(), -a.y(), a.x(), T(0);
  return S;
}
}  // namespace detail

}  // namespace conga::dynamics
