#pragma once
/// Line alignment (paper eq. 24, experiment C): E = (M1 L1 M̃1) × (M2 L2 M̃2), the commutator of
/// two lines fixed in the end-effector frames, moved into the world.
///
/// The commutator of two lines (grade 3) has grade 2; it vanishes exactly when the lines are the
/// same line (either direction): parallel but distinct lines leave a translation part, skew or
/// crossing lines a rotation part. Rows: the blades of `blades` in blade order.
/// Jacobian: [∂Y1 × Y2 | Y1 × ∂Y2], ∂Y_k = 2⟨∂M_k L_k M̃_k⟩ (fused per column).
#include "conga/cdts/residual.hpp"

namespace conga::cdts {

template <class T, int N1, int N2, Mask First = masks::line, Mask Second = masks::line>
class LineAlignmentResidual
    : public Residual<LineAlignmentResidual<T, N1, N2, First, Second>, T, N1, N2> {
  using Base = Residual<LineAlignmentResidual<T, N1, N2, First, Second>, T, N1, N2>;
  using Differential1 = SandwichDifferential<T, masks::motor, First>;
  using Differential2 = SandwichDifferential<T, masks::motor, Second>;

 public:
  using Workspace = typename Base::Workspace;
  static constexpr Mask blades = product_mask_v<ProductKind::commutator,
                                                Differential1::result_mask,
                                                Differential2::result_mask>;
  static constexpr int rows_at_compile_time = mask_size(blades);

  /// `line1` in end-effector frame 1, `line2` in end-effector frame 2 (OPNS lines; the paper's
  /// x-axis line is e0 ∧ (e0 + e1 + ½e∞) ∧ e∞ = line({0,0,0}, {1,0,0})).
  LineAlignmentResidual(SharedWorkspace<T, N1, N2> workspace,
                        const Multivector<T, First>& line1,
                        const Multivector<T, Second>& line2)
      : Base(std::move(workspace)), line1_(line1), line2_(line2) {
    detail::check_argument(line1, "LineAlignmentResidual", "line1");
    detail::check_argument(line2, "LineAlignmentResidual", "line2");
  }

  template <class R, class J>
  void evaluate(Workspace& ws, R&& r, J* J_r_q) const {
    // Jacobian first: the arms' FK-with-Jacobian pass then provides the motors the values use too
    // (the chain's motor-only pass may differ from it by rounding).
    // The arms' Jacobians are read in place, as their columns of the stacked motor Jacobians.
    const typename Workspace::MotorJacobianType* J1 = nullptr;
    const typename Workspace::MotorJacobianType* J2 = nullptr;
    if (J_r_q != nullptr) {
      J1 = &ws.motor_jacobian(Motion::arm1);
      J2 = &ws.motor_jacobian(Motion::arm2);
    }
    const auto Y1 = apply(ws.motor1(), line1_);
    const auto Y2 = apply(ws.motor2(), line2_);
    if (J_r_q != nullptr) {
      const Eigen::Index n1 = ws.system().dof1(), n2 = ws.system().dof2();
      // Arm 1: dY1 × Y2 with dY1 = 2⟨dM1 L1 M̃1⟩; arm 2: Y1 × dY2. Each a fixed map · J_k.
      constexpr Mask m1 = Differential1::result_mask, m2 = Differential2::result_mask;
      const Eigen::Matrix<T, rows_at_compile_time, 8> map1 =
          right_product_matrix<ProductKind::commutator, m1, blades>(Y2).lazyProduct(
              sandwich_matrix(ws.motor1(), line1_));
      const Eigen::Matrix<T, rows_at_compile_time, 8> map2 =
          left_product_matrix<ProductKind::commutator, m2, blades>(Y1).lazyProduct(
              sandwich_matrix(ws.motor2(), line2_));
      J_r_q->leftCols(n1) = map1.lazyProduct(J1->leftCols(n1));
      J_r_q->rightCols(n2) = map2.lazyProduct(J2->rightCols(n2));
    }
    detail::write_value(r, Multivector<T, blades>(commutator(Y1, Y2)));
  }

 private:
  Multivector<T, First> line1_;
  Multivector<T, Second> line2_;
};

template <class T, int N1, int N2, Mask First, Mask Second>
LineAlignmentResidual(SharedWorkspace<T, N1, N2>,
                      const Multivector<T, First>&,
                      const Multivector<T, Second>&)
    -> LineAlignmentResidual<T, N1, N2, First, Second>;

#if defined(CONGA_PRECOMPILED)
CONGA_CDTS_RESIDUAL_CALL_INSTANTIATIONS(extern template, LineAlignmentResidual)
#endif

}  // namespace conga::cdts
