#pragma once
/// The relative motor of the cooperative dual-task space (paper eq. 6–7).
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

/// M_r with its analytic Jacobian (eq. 7): J_mr_q = [M̃2 ∂M1/∂q1 | (∂M2/∂q2)~ M1],
/// 8 × (N1 + N2), columns [q1 | q2]. A dynamic-size J_mr_q is resized.
template <class T, int N1, int N2>
Motor<T> relative_motor(const ArmKinematics<T, N1>& arm1,
                        const ArmKinematics<T, N2>& arm2,
                        MotorJacobian<T, joint_sum(N1, N2)>* J_mr_q = nullptr) {
  const Motor<T> M2_reverse = reverse(arm2.motor);
  if (J_mr_q != nullptr) {
    const Eigen::Index n1 = arm1.joints(), n2 = arm2.joints();
    J_mr_q->resize(8, n1 + n2);
    // Arm 1: dM_r = M̃2 dM1. Arm 2: dM_r = (dM2)~ M1 = S (M̃1 dM2), with S the reverse signs —
    // each a fixed 8×8 map applied to the arm's 8×N_k Jacobian.
    J_mr_q->leftCols(n1) =
        left_product_matrix<ProductKind::geometric, masks::motor, masks::motor>(M2_reverse)
            .lazyProduct(arm1.jacobian);
    const Eigen::Matrix<T, 8, 8> arm2_map =
        reverse_signs<T, masks::motor>().asDiagonal() *
        left_product_matrix<ProductKind::geometric, masks::motor, masks::motor>(
            Motor<T>(reverse(arm1.motor)));
    J_mr_q->rightCols(n2) = arm2_map.lazyProduct(arm2.jacobian);
  }
  return M2_reverse * arm1.motor;
}

}  // namespace conga::cdts
