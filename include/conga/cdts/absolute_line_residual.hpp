#pragma once
/// Absolute line orientation (paper eq. 25, experiments C and D): E = (T_a L T̃_a) × (M_a L M̃_a).
///
/// L is a line through the origin (e.g. the z axis). T_a L T̃_a is that line moved to the absolute
/// position without rotation; M_a L M̃_a is the absolute frame's own copy of L. Both pass through
/// the absolute position, so their commutator (grade 2) vanishes exactly when the absolute frame's
/// L-axis is parallel (or antiparallel) to the world's L direction — "keep the plate level" for L
/// the z axis. Rows: the blades of `blades` in blade order. Both factors depend on all of q:
/// ∂E = ∂Y_t × Y_a + Y_t × ∂Y_a with ∂Y_t = 2⟨∂T_a L T̃_a⟩, ∂Y_a = 2⟨∂M_a L M̃_a⟩.
#include "conga/cdts/residual.hpp"

namespace conga::cdts {

template <class T, int N1, int N2, Mask Primitive = masks::line>
class AbsoluteLineResidual
    : public Residual<AbsoluteLineResidual<T, N1, N2, Primitive>, T, N1, N2> {
  using Base = Residual<AbsoluteLineResidual<T, N1, N2, Primitive>, T, N1, N2>;
  using TranslatorDifferential = SandwichDifferential<T, masks::translator, Primitive>;
  using MotorDifferential = SandwichDifferential<T, masks::motor, Primitive>;

 public:
  using Workspace = typename Base::Workspace;
  static constexpr Mask blades = product_mask_v<ProductKind::commutator,
                                                TranslatorDifferential::result_mask,
                                                MotorDifferential::result_mask>;
  static constexpr int rows_at_compile_time = mask_size(blades);

  AbsoluteLineResidual(SharedWorkspace<T, N1, N2> workspace,
                       const Multivector<T, Primitive>& line,
                       Chart absolute_chart = Chart::decoupled)
      : Base(std::move(workspace)), line_(line), chart_(absolute_chart) {
    detail::check_argument(line, "AbsoluteLineResidual", "the line");
  }

  template <class R, class J>
  void evaluate(Workspace& ws, R&& r, J* J_r_q) const {
    if (J_r_q != nullptr) {
      const auto& J_ta = ws.absolute_translator_jacobian(chart_);
      const auto& J_ma = ws.absolute_motor_jacobian(chart_);
      const Translator<T>& T_a = ws.absolute_translator(chart_);
      const Motor<T>& M_a = ws.absolute_motor(chart_);
      const auto Y_t = apply(T_a, line_);
      const auto Y_a = apply(M_a, line_);
      // dE = dY_t × Y_a + Y_t × dY_a, dY_t = 2⟨dT_a L T̃_a⟩, dY_a = 2⟨dM_a L M̃_a⟩.
      constexpr Mask mt = TranslatorDifferential::result_mask, ma = MotorDifferential::result_mask;
      const Eigen::Matrix<T, rows_at_compile_time, 4> map_t =
          right_product_matrix<ProductKind::commutator, mt, blades>(Y_a).lazyProduct(
              sandwich_matrix(T_a, line_));
      const Eigen::Matrix<T, rows_at_compile_time, 8> map_a =
          left_product_matrix<ProductKind::commutator, ma, blades>(Y_t).lazyProduct(
              sandwich_matrix(M_a, line_));
      *J_r_q = map_t.lazyProduct(J_ta) + map_a.lazyProduct(J_ma);
    }
    const auto Y_t = apply(ws.absolute_translator(chart_), line_);
    const auto Y_a = apply(ws.absolute_motor(chart_), line_);
    detail::write_value(r, Multivector<T, blades>(commutator(Y_t, Y_a)));
  }

 private:
  Multivector<T, Primitive> line_;
  Chart chart_;
};

template <class T, int N1, int N2, Mask Primitive, class... Rest>
AbsoluteLineResidual(SharedWorkspace<T, N1, N2>, const Multivector<T, Primitive>&, Rest...)
    -> AbsoluteLineResidual<T, N1, N2, Primitive>;

#if defined(CONGA_PRECOMPILED)
CONGA_CDTS_RESIDUAL_CALL_INSTANTIATIONS(extern template, AbsoluteLineResidual)
#endif

}  // namespace conga::cdts
