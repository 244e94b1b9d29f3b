#pragma once
/// The absolute motor of the cooperative dual-task space (paper eq. 8–10) and its translator
/// (needed by eq. 25).
///
///   M_{r/2} = exp(½ log M_r),   M_a = M2 M_{r/2},
///   J_ma_q = M2 J_{r/2} + [0 | J2 M_{r/2}],   J_{r/2} = J_exp(½ log M_r) ½ J_log(M_r) J_mr_q.
///
/// Chart::decoupled (the default) halves the relative rotation angle about the origin of frame 2
/// and the relative translation separately: the absolute position is then exactly the midpoint of
/// the two end-effector positions and the absolute orientation is the slerp midpoint of the two
/// orientations (the DQ-CDTS absolute pose). Chart::screw takes the screw logarithm:
/// M_{r/2} M_{r/2} = M_r, the half of the constant-twist motion from frame 2 to frame 1.
///
/// Hemisphere: the logarithms take the rotor part with scalar part ≥ 0 (−M_r instead of M_r
/// otherwise, the same motion), so the half rotation is by θ/2 with θ ∈ [0, π] the relative
/// rotation angle, about the relative axis. Both charts are smooth for θ < π; at θ = π exactly the
/// two half motions about ±n are equally valid and the result jumps between them (no NaN: the
/// choice is the algebra's log at scalar part 0). The half motor does not depend on the signs of
/// M1 and M2 (M_r and −M_r give the same M_{r/2}); M_a has the sign of M2.
#include "conga/algebra/eigen.hpp"
#include "conga/cdts/half_motor.hpp"
#include "conga/cdts/jacobian_products.hpp"
#include "conga/cdts/relative_motor.hpp"
#include "conga/cdts/types.hpp"

namespace conga::cdts {

namespace detail {

/// The Jacobian forms' body (eq. 9–10): M_a from M_r, J_mr_q (8 × (N1 + N2)) and arm 2's motor
/// and Jacobian (8 × N2, matrices or blocks), J_ma_q written into an 8 × (N1 + N2) matrix or view
/// (not J_mr_q itself).
template <class T, class DerivedJr, class Derived2, class Out>
Motor<T> absolute_motor_jacobian(const Motor<T>& M_r,
                                 const Eigen::MatrixBase<DerivedJr>& J_mr_q,
                                 const Motor<T>& M2,
                                 const Eigen::MatrixBase<Derived2>& J_m2_q2,
                                 Chart chart,
                                 Out& J_ma_q) {
  Eigen::Matrix<T, 8, 8> J_h_mr;
  const Motor<T> H = half_motor(M_r, chart, &J_h_mr);
  // J_ma_q = M2 J_{r/2} + [0 | J2 M_{r/2}] with J_{r/2} = J_h_mr J_mr_q (eq. 9–10): the fixed
  // maps dM ↦ M2 dM and dM2 ↦ dM2 M_{r/2} as 8×8 matrices, composed once.
  // (lazyProduct: coefficient-based products, unrolled for these small fixed sizes; Eigen's
  // default would pack them for its large-matrix kernel.)
  const Eigen::Matrix<T, 8, 8> M2_times_half =
      left_product_matrix<ProductKind::geometric, masks::motor, masks::motor>(M2).lazyProduct(
          J_h_mr);
  multiply_columns<false>(M2_times_half, J_mr_q, J_ma_q);
  multiply_columns<true>(
      right_product_matrix<ProductKind::geometric, masks::motor, masks::motor>(H), J_m2_q2,
      J_ma_q.rightCols(J_m2_q2.cols()));
  return M2 * H;
}

/// The body of translator_part's Jacobian forms, into a 4 × N matrix or view.
template <class T, class DerivedJ, class Out>
Translator<T> translator_part_jacobian(const Motor<T>& M,
                                       const Eigen::MatrixBase<DerivedJ>& J_m_q,
                                       Out& J_t_q) {
  const Rotor<T> R = rotor_part(M);
  // dT = ⟨dM R̃ + M (dR)~⟩_{e∞}: the first term maps dM by R̃ from the right, the second reads
  // dR = rotor part of dM, reverses it and multiplies by M from the left. The map gets a zero
  // first row (the scalar part of T stays 1) so that one 4×8 product fills J_t_q.
  constexpr Mask out = masks::translation_bivector;
  Eigen::Matrix<T, 4, 8> map = Eigen::Matrix<T, 4, 8>::Zero();
  map.template bottomRows<3>() =
      right_product_matrix<ProductKind::geometric, masks::motor, out>(Rotor<T>(reverse(R)));
  const Eigen::Matrix<T, 3, 4> from_rotor =
      left_product_matrix<ProductKind::geometric, masks::rotor, out>(M);
  map.template block<3, 1>(1, 0) += from_rotor.template leftCols<1>();
  map.template block<3, 3>(1, 1) -= from_rotor.template rightCols<3>();
  multiply_columns<false>(map, J_m_q, J_t_q);
  Translator<T> value = project<masks::translation_bivector>(M * reverse(R));
  value[0] = T(1);
  return value;
}

}  // namespace detail

/// M_a = M2 M_{r/2} from an already computed relative motor and its Jacobian (so that asking for
/// both costs one relative Jacobian). J_mr_q is 8 × (N1 + N2), columns [q1 | q2]; J_ma_q gets the
/// same shape (eq. 9; resized when dynamic; nullptr: M_a alone).
template <class T, int N2, class DerivedJr>
Motor<T> absolute_motor(const Motor<T>& M_r,
                        const Eigen::MatrixBase<DerivedJr>& J_mr_q,
                        const ArmKinematics<T, N2>& arm2,
                        Chart chart,
                        MotorJacobian<T, DerivedJr::ColsAtCompileTime>* J_ma_q) {
  if (J_ma_q == nullptr) return arm2.motor * half_motor(M_r, chart);
  J_ma_q->resize(8, J_mr_q.cols());
  return detail::absolute_motor_jacobian(M_r, J_mr_q, arm2.motor, arm2.jacobian, chart, *J_ma_q);
}

/// The same, writing J_ma_q into an Eigen matrix or a block of one of J_mr_q's size (checked as
/// for relative_motor; conventions §3). Bit for bit the pointer form.
template <class T, int N2, class DerivedJr, class DerivedJa>
Motor<T> absolute_motor(const Motor<T>& M_r,
                        const Eigen::MatrixBase<DerivedJr>& J_mr_q,
                        const ArmKinematics<T, N2>& arm2,
                        Chart chart,
                        const Eigen::MatrixBase<DerivedJa>& J_ma_q) {
  auto J = detail::output_jacobian<T, 8, DerivedJr::ColsAtCompileTime>(J_ma_q, J_mr_q.cols(),
                                                                       "absolute_motor");
  return detail::absolute_motor_jacobian(M_r, J_mr_q, arm2.motor, arm2.jacobian, chart, J);
}

/// M_a = M2 exp(½ log(M̃2 M1)) (eq. 8) with its Jacobian (eq. 9–10), 8 × (N1 + N2).
template <class T, int N1, int N2>
Motor<T> absolute_motor(const ArmKinematics<T, N1>& arm1,
                        const ArmKinematics<T, N2>& arm2,
                        Chart chart = Chart::decoupled,
                        MotorJacobian<T, joint_sum(N1, N2)>* J_ma_q = nullptr) {
  if (J_ma_q == nullptr)
    return arm2.motor * half_motor(relative_motor(arm1.motor, arm2.motor), chart);
  MotorJacobian<T, joint_sum(N1, N2)> J_mr_q;
  const Motor<T> M_r = relative_motor(arm1, arm2, &J_mr_q);
  return absolute_motor(M_r, J_mr_q, arm2, chart, J_ma_q);
}

/// The same, writing J_ma_q into an Eigen matrix or a block of one, 8 × (N1 + N2) (checked as for
/// relative_motor). Bit for bit the pointer form.
template <class T, int N1, int N2, class DerivedJ>
Motor<T> absolute_motor(const ArmKinematics<T, N1>& arm1,
                        const ArmKinematics<T, N2>& arm2,
                        Chart chart,
                        const Eigen::MatrixBase<DerivedJ>& J_ma_q) {
  auto J = detail::output_jacobian<T, 8, joint_sum(N1, N2)>(J_ma_q, arm1.joints() + arm2.joints(),
                                                            "absolute_motor");
  MotorJacobian<T, joint_sum(N1, N2)> J_mr_q;
  const Motor<T> M_r = relative_motor(arm1, arm2, &J_mr_q);
  return detail::absolute_motor_jacobian(M_r, J_mr_q, arm2.motor, arm2.jacobian, chart, J);
}

/// The translator of a motor, T = 1 + ⟨M R̃⟩_{e1∞,e2∞,e3∞} with R the rotor part of M: the
/// motion M = T R without its rotation (T = 1 − ½ t e∞, t the position of M's frame). Its
/// scalar part is exactly 1.
template <class T>
[[nodiscard]] Translator<T> translator_part(const Motor<T>& M) {
  Translator<T> out = project<masks::translation_bivector>(M * reverse(rotor_part(M)));
  out[0] = T(1);
  return out;
}
/// T with its Jacobian from ∂M/∂q (4 × N, coefficients {1, e1∞, e2∞, e3∞}; the first row is
/// zero; resized when dynamic; nullptr: T alone).
template <class T, class DerivedJ>
Translator<T> translator_part(
    const Motor<T>& M,
    const Eigen::MatrixBase<DerivedJ>& J_m_q,
    MultivectorJacobian<T, masks::translator, DerivedJ::ColsAtCompileTime>* J_t_q) {
  if (J_t_q == nullptr) return translator_part(M);
  J_t_q->resize(4, J_m_q.cols());
  return detail::translator_part_jacobian(M, J_m_q, *J_t_q);
}
/// The same, writing J_t_q into an Eigen matrix or a block of one, 4 × (J_m_q's columns).
template <class T, class DerivedJ, class DerivedJt>
Translator<T> translator_part(const Motor<T>& M,
                              const Eigen::MatrixBase<DerivedJ>& J_m_q,
                              const Eigen::MatrixBase<DerivedJt>& J_t_q) {
  auto J = detail::output_jacobian<T, 4, DerivedJ::ColsAtCompileTime>(J_t_q, J_m_q.cols(),
                                                                      "translator_part");
  return detail::translator_part_jacobian(M, J_m_q, J);
}

/// The absolute translator T_a (eq. 25): the translation part of M_a, which moves the world
/// origin to the absolute position (for Chart::decoupled the midpoint of the end effectors).
template <class T, int N1, int N2>
Translator<T> absolute_translator(
    const ArmKinematics<T, N1>& arm1,
    const ArmKinematics<T, N2>& arm2,
    Chart chart = Chart::decoupled,
    MultivectorJacobian<T, masks::translator, joint_sum(N1, N2)>* J_ta_q = nullptr) {
  if (J_ta_q == nullptr) return translator_part(absolute_motor(arm1, arm2, chart));
  MotorJacobian<T, joint_sum(N1, N2)> J_ma_q;
  const Motor<T> M_a = absolute_motor(arm1, arm2, chart, &J_ma_q);
  return translator_part(M_a, J_ma_q, J_ta_q);
}

/// The same, writing J_ta_q into an Eigen matrix or a block of one, 4 × (N1 + N2) (checked as
/// for relative_motor). Bit for bit the pointer form.
template <class T, int N1, int N2, class DerivedJ>
Translator<T> absolute_translator(const ArmKinematics<T, N1>& arm1,
                                  const ArmKinematics<T, N2>& arm2,
                                  Chart chart,
                                  const Eigen::MatrixBase<DerivedJ>& J_ta_q) {
  auto J = detail::output_jacobian<T, 4, joint_sum(N1, N2)>(J_ta_q, arm1.joints() + arm2.joints(),
                                                            "absolute_translator");
  MotorJacobian<T, joint_sum(N1, N2)> J_ma_q;
  const Motor<T> M_a = absolute_motor(arm1, arm2, chart, &J_ma_q);
  return detail::translator_part_jacobian(M_a, J_ma_q, J);
}

}  // namespace conga::cdts
