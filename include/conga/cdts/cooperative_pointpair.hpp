#pragma once
/// End-effector points and the cooperative pointpair (paper eq. 11–14).
///
///   X_k = M_k e0 M̃_k,   P = X1 ∧ X2,   J_p_q = [J_x1 ∧ X2 | X1 ∧ J_x2]
///
/// with J_xk = ∂X_k/∂q_k = 2⟨(∂M_k) e0 M̃_k⟩₁ (the two terms of eq. 13 resp. 14 are reverses of
/// each other, see jacobian_products.hpp). Each column block depends on its own arm only, which is
/// why the pointpair Jacobian is not the stack of the two point Jacobians: arm 1's columns are
/// wedged with arm 2's current point and vice versa (section III-B).
///
/// Coincident end effectors (X1 = X2): P = 0 exactly and J_p_q stays finite (it is the wedge of
/// finite vectors), but both blocks then lie in the span of X1 ∧ (·), so the residuals built on P
/// (eq. 17, 19) vanish whatever the target and their Jacobians lose rank — the singularity of
/// section III-B. Nothing here divides by |P|, so no NaN arises.
#include "conga/algebra/point.hpp"
#include "conga/algebra/versor.hpp"
#include "conga/cdts/jacobian_products.hpp"
#include "conga/cdts/types.hpp"
#include "conga/kinematics/motor_parts.hpp"

namespace conga::cdts {

namespace detail {

/// M e0 M̃ written out, for any motor M (unit or not): with the rotor part m0..m3 and the dual
/// part m4..m7,
///   x = −2 (m7 (m1, m2, m3) + m0 (m4, m5, m6) + (m4, m5, m6) × (m1, m2, m3))   (e1, e2, e3),
///   e0: m0² + m1² + m2² + m3²,   e∞: 2 (m4² + m5² + m6² + m7²):
/// the same polynomial as the two geometric products, in 25 multiplications instead of about
/// 100. x is the kinematics' translation_of(M) (the translation of a unit motor, for which the
/// e∞ part is ½|x|²). docs/math/cdts.md §5.1.
template <class T>
[[nodiscard]] Point<T> origin_sandwich(const Motor<T>& M) {
  const Eigen::Matrix<T, 3, 1> x = conga::detail::translation_of(M);
  return Point<T>{{x[0], x[1], x[2], M[0] * M[0] + M[1] * M[1] + M[2] * M[2] + M[3] * M[3],
                   T(2) * (M[4] * M[4] + M[5] * M[5] + M[6] * M[6] + M[7] * M[7])}};
}

/// ∂(M e0 M̃)/∂M, the 5 × 8 matrix of the differential of origin_sandwich (rows e1, e2, e3, e0,
/// e∞; columns the motor's blades): the point Jacobian is this matrix times ∂M/∂q.
template <class T>
[[nodiscard]] Eigen::Matrix<T, 5, 8> origin_sandwich_matrix(const Motor<T>& M) {
  const T &m0 = M[0], &m1 = M[1], &m2 = M[2], &m3 = M[3];
  const T &m4 = M[4], &m5 = M[5], &m6 = M[6], &m7 = M[7];
  Eigen::Matrix<T, 5, 8> S;
  S << m4, m7, -m6, m5, m0, m3, -m2, m1,  //
      m5, m6, m7, -m4, -m3, m0, m1, m2,   //
      m6, -m5, m4, m7, m2, -m1, m0, m3,   //
      m0, m1, m2, m3, T(0), T(0), T(0), T(0), T(0), T(0), T(0), T(0), m4, m5, m6, m7;
  S.template topRows<3>() *= T(-2);
  S.row(3) *= T(2);
  S.row(4) *= T(4);
  return S;
}

/// X = M e0 M̃ and J_x_q = ∂X/∂q from J_m_q = ∂M/∂q (8 × N): 5 × N, written column by column.
template <class T, class DJ, class DOut>
Point<T> origin_sandwich_jacobian(const Motor<T>& M,
                                  const Eigen::MatrixBase<DJ>& J_m_q,
                                  DOut&& J_x_q) {
  multiply_columns<false>(origin_sandwich_matrix(M), J_m_q, J_x_q);
  return origin_sandwich(M);
}

}  // namespace detail

/// X = M e0 M̃: the conformal point (weight 1) at the origin of the end-effector frame.
template <class T>
[[nodiscard]] Point<T> end_effector_point(const Motor<T>& M) {
  return detail::origin_sandwich(M);
}

/// X_k with J_x_q = ∂X_k/∂q_k (5 × N, rows {e1, e2, e3, e0, e∞}; the e0 row is zero up to rounding,
/// since the weight of M e0 M̃ is the squared norm of the rotor part).
template <class T, int N>
Point<T> end_effector_point(const ArmKinematics<T, N>& arm,
                            MultivectorJacobian<T, masks::point, N>* J_x_q = nullptr) {
  if (J_x_q == nullptr) return end_effector_point(arm.motor);
  J_x_q->resize(5, arm.joints());
  return detail::origin_sandwich_jacobian(arm.motor, arm.jacobian, *J_x_q);
}

/// The same, writing J_x_q into an Eigen matrix or a block of one, 5 × N (conventions §3: sizes
/// checked before anything is written). The sandwich's Jacobian kernel needs an exact matrix, so
/// this form computes into one and copies it (5 × N coefficients): bit for bit the pointer form.
template <class T, int N, class DerivedJ>
Point<T> end_effector_point(const ArmKinematics<T, N>& arm,
                            const Eigen::MatrixBase<DerivedJ>& J_x_q) {
  auto J = detail::output_jacobian<T, 5, N>(J_x_q, arm.joints(), "end_effector_point");
  MultivectorJacobian<T, masks::point, N> J_exact;
  const Point<T> X = end_effector_point(arm, &J_exact);
  J = J_exact;
  return X;
}

namespace detail {

/// The Jacobian forms' body (eq. 13–14) into a 10 × (N1 + N2) matrix or view.
template <class T, class D1, class D2, class Out>
PointPair<T> cooperative_pointpair_jacobian(const Point<T>& X1,
                                            const Eigen::MatrixBase<D1>& J_x1_q1,
                                            const Point<T>& X2,
                                            const Eigen::MatrixBase<D2>& J_x2_q2,
                                            Out& J_p_q) {
  // eq. 13: dX1 ∧ X2; eq. 14: X1 ∧ dX2 (the two terms of each are the sandwich's, folded into
  // J_x1, J_x2). Each is a fixed 10×5 map applied to the point Jacobian.
  multiply_columns<false>(right_product_matrix<ProductKind::outer, masks::point>(X2), J_x1_q1,
                          J_p_q.leftCols(J_x1_q1.cols()));
  multiply_columns<false>(left_product_matrix<ProductKind::outer, masks::point>(X1), J_x2_q2,
                          J_p_q.rightCols(J_x2_q2.cols()));
  return X1 ^ X2;
}

}  // namespace detail

/// P = X1 ∧ X2 from the two points and their Jacobians (any column counts), J_p_q (10 × (N1+N2),
/// rows = the 10 grade-2 blades in blade order {e23, e31, e12, e1∞, e2∞, e3∞, e01, e02, e03, e0∞};
/// resized when dynamic; nullptr: P alone).
template <class T, class D1, class D2, int N>
PointPair<T> cooperative_pointpair(const Point<T>& X1,
                                   const Eigen::MatrixBase<D1>& J_x1_q1,
                                   const Point<T>& X2,
                                   const Eigen::MatrixBase<D2>& J_x2_q2,
                                   MultivectorJacobian<T, masks::point_pair, N>* J_p_q) {
  if (J_p_q == nullptr) return X1 ^ X2;
  J_p_q->resize(10, J_x1_q1.cols() + J_x2_q2.cols());
  return detail::cooperative_pointpair_jacobian(X1, J_x1_q1, X2, J_x2_q2, *J_p_q);
}

/// The same, writing J_p_q into an Eigen matrix or a block of one, 10 × (N1 + N2)
/// (conventions §3): compile-time sizes that differ do not compile, run-time sizes that differ
/// throw std::invalid_argument before anything is written. Bit for bit the pointer form.
template <class T, class D1, class D2, class DerivedJ>
PointPair<T> cooperative_pointpair(const Point<T>& X1,
                                   const Eigen::MatrixBase<D1>& J_x1_q1,
                                   const Point<T>& X2,
                                   const Eigen::MatrixBase<D2>& J_x2_q2,
                                   const Eigen::MatrixBase<DerivedJ>& J_p_q) {
  auto J = detail::output_jacobian<T, 10, joint_sum(D1::ColsAtCompileTime, D2::ColsAtCompileTime)>(
      J_p_q, J_x1_q1.cols() + J_x2_q2.cols(), "cooperative_pointpair");
  return detail::cooperative_pointpair_jacobian(X1, J_x1_q1, X2, J_x2_q2, J);
}

/// P = (M1 e0 M̃1) ∧ (M2 e0 M̃2) (eq. 11) with J_p_q (eq. 12–14), columns [q1 | q2].
template <class T, int N1, int N2>
PointPair<T> cooperative_pointpair(
    const ArmKinematics<T, N1>& arm1,
    const ArmKinematics<T, N2>& arm2,
    MultivectorJacobian<T, masks::point_pair, joint_sum(N1, N2)>* J_p_q = nullptr) {
  if (J_p_q == nullptr) return end_effector_point(arm1.motor) ^ end_effector_point(arm2.motor);
  MultivectorJacobian<T, masks::point, N1> J_x1;
  MultivectorJacobian<T, masks::point, N2> J_x2;
  const Point<T> X1 = end_effector_point(arm1, &J_x1);
  const Point<T> X2 = end_effector_point(arm2, &J_x2);
  return cooperative_pointpair(X1, J_x1, X2, J_x2, J_p_q);
}

/// The same, writing J_p_q into an Eigen matrix or a block of one, 10 × (N1 + N2) (checked as
/// above). Bit for bit the pointer form.
template <class T, int N1, int N2, class DerivedJ>
PointPair<T> cooperative_pointpair(const ArmKinematics<T, N1>& arm1,
                                   const ArmKinematics<T, N2>& arm2,
                                   const Eigen::MatrixBase<DerivedJ>& J_p_q) {
  auto J = detail::output_jacobian<T, 10, joint_sum(N1, N2)>(J_p_q, arm1.joints() + arm2.joints(),
                                                             "cooperative_pointpair");
  MultivectorJacobian<T, masks::point, N1> J_x1;
  MultivectorJacobian<T, masks::point, N2> J_x2;
  const Point<T> X1 = end_effector_point(arm1, &J_x1);
  const Point<T> X2 = end_effector_point(arm2, &J_x2);
  return detail::cooperative_pointpair_jacobian(X1, J_x1, X2, J_x2, J);
}

}  // namespace conga::cdts
