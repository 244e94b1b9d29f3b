#pragma once
/// The relative motor of the cooperative dual-task space (paper eq. 6–7).
#include <Eigen/Core>

#include "conga/algebra/operations.hpp"
#include "conga/cdts/jacobian_products.hpp"
#include "conga/cdts/types.hpp"

namespace conga::cdts {

/// M_r = M̃2 M1 (eq. 6): the pose of end effector 1 in the frame of end effector 2. For unit
/// motors M_r is a unit motor; its sign follows the signs of M1 and M2.
template <class T>
[[nodiscard]] Motor<T> relative_motor(const Motor<T>& M1, const Motor<T>& M2) {
  return reverse(M2) * M1;
}

namespace detail {

/// The Jacobian forms' body (eq. 7), from each arm's motor and 8×N_k Jacobian (matrices or
/// blocks), into J_mr_q, already 8 × (N1 + N2).
template <class T, class D1, class D2, class Out>
Motor<T> relative_motor_jacobian(const Motor<T>& M1,
                                 const Eigen::MatrixBase<D1>& J_m1_q1,
                                 const Motor<T>& M2,
                                 const Eigen::MatrixBase<D2>& J_m2_q2,
                                 Out& J_mr_q) {
  const Motor<T> M2_reverse = reverse(M2);
  const Eigen::Index n1 = J_m1_q1.cols(), n2 = J_m2_q2.cols();
  // Arm 1: dM_r = M̃2 dM1. Arm 2: dM_r = (dM2)~ M1 = S (M̃1 dM2), with S the reverse signs —
  // each a fixed 8×8 map applied to the arm's 8×N_k Jacobian.
  multiply_columns<false>(
      left_product_matrix<ProductKind::geometric, masks::motor, masks::motor>(M2_reverse), J_m1_q1,
      J_mr_q.leftCols(n1));
  const Eigen::Matrix<T, 8, 8> arm2_map =
      reverse_signs<T, masks::motor>().asDiagonal() *
      left_product_matrix<ProductKind::geometric, masks::motor, masks::motor>(
          Motor<T>(reverse(M1)));
  multiply_columns<false>(arm2_map, J_m2_q2, J_mr_q.rightCols(n2));
  return M2_reverse * M1;
}

}  // namespace detail

/// M_r with its analytic Jacobian (eq. 7): J_mr_q = [M̃2 ∂M1/∂q1 | (∂M2/∂q2)~ M1],
/// 8 × (N1 + N2), columns [q1 | q2]. A dynamic-size J_mr_q is resized; nullptr: M_r alone.
template <class T, int N1, int N2>
Motor<T> relative_motor(const ArmKinematics<T, N1>& arm1,
                        const ArmKinematics<T, N2>& arm2,
                        MotorJacobian<T, joint_sum(N1, N2)>* J_mr_q = nullptr) {
  if (J_mr_q == nullptr) return relative_motor(arm1.motor, arm2.motor);
  J_mr_q->resize(8, arm1.joints() + arm2.joints());
  return detail::relative_motor_jacobian(arm1.motor, arm1.jacobian, arm2.motor, arm2.jacobian,
                                         *J_mr_q);
}

/// The same, writing J_mr_q into an Eigen matrix or a block of one, e.g. `J.leftCols<14>()` of a
/// stacked Jacobian (conventions §3). It must be 8 × (N1 + N2): compile-time sizes that differ do
/// not compile, run-time sizes that differ throw std::invalid_argument before anything is
/// written. Bit for bit the pointer form.
template <class T, int N1, int N2, class DerivedJ>
Motor<T> relative_motor(const ArmKinematics<T, N1>& arm1,
                        const ArmKinematics<T, N2>& arm2,
                        const Eigen::MatrixBase<DerivedJ>& J_mr_q) {
  auto J = detail::output_jacobian<T, 8, joint_sum(N1, N2)>(J_mr_q, arm1.joints() + arm2.joints(),
                                                            "relative_motor");
  return detail::relative_motor_jacobian(arm1.motor, arm1.jacobian, arm2.motor, arm2.jacobian, J);
}

}  // namespace conga::cdts
