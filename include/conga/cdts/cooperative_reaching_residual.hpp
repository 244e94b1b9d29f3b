#pragma once
/// Cooperative reaching (paper eq. 17–18, experiment A): E = X_target ∧ P with P = X1 ∧ X2 the
/// cooperative pointpair, J = X_target ∧ J_p_q.
///
/// For a point target, X_t ∧ X1 ∧ X2 is the circle through the three points; it vanishes exactly
/// when the target coincides with one of the two end effectors — whichever is closer is free to go
/// there — and also, whatever the target, when the end effectors coincide (P = 0, section III-B).
/// The eq. 23 pattern (min ‖q − q0‖² subject to E = 0) does not keep them apart: for a target out
/// of reach it would bring the hands together. So the residual refuses to evaluate closer than
/// min_separation (residual.hpp); examples/experiments/reach_point.hpp divides E by |x1 − x2|,
/// which removes the zero altogether. Rows: the
/// 10 grade-3 blades in blade order {e123, e23∞, e31∞, e12∞, e01∞, e02∞, e03∞, e023, e031, e012}.
#include "conga/cdts/residual.hpp"

namespace conga::cdts {

template <class T, int N1, int N2, Mask Target = masks::point>
class CooperativeReachingResidual
    : public Residual<CooperativeReachingResidual<T, N1, N2, Target>, T, N1, N2> {
  using Base = Residual<CooperativeReachingResidual<T, N1, N2, Target>, T, N1, N2>;

 public:
  using Workspace = typename Base::Workspace;
  static constexpr Mask blades = product_mask_v<ProductKind::outer, Target, masks::point_pair>;
  static constexpr int rows_at_compile_time = mask_size(blades);
  static_assert(rows_at_compile_time > 0, "X_target ∧ P is identically zero for this type");

  /// `min_separation` [m]: below this |x1 − x2| the residual refuses to evaluate (the
  /// coincident zero, see residual.hpp); 0 turns the check off. Throws std::invalid_argument for
  /// a zero or non-finite target or a negative or non-finite min_separation.
  CooperativeReachingResidual(SharedWorkspace<T, N1, N2> workspace,
                              const Multivector<T, Target>& target,
                              double min_separation = kDefaultMinSeparation)
      : Base(std::move(workspace)),
        target_(target),
        min_separation_(
            detail::checked_min_separation(min_separation, "CooperativeReachingResidual")) {
    detail::check_argument(target, "CooperativeReachingResidual", "the target");
  }

  [[nodiscard]] double min_separation() const noexcept { return min_separation_; }
  /// False while the end effectors are closer than min_separation().
  bool evaluable(Workspace& ws) const { return detail::separated(ws, min_separation_); }

  template <class R, class J>
  void evaluate(Workspace& ws, R&& r, J* J_r_q) const {
    if (J_r_q != nullptr)
      detail::multiply_columns<false>(map_, ws.cooperative_pointpair_jacobian(), *J_r_q);
    detail::write_value(r, Multivector<T, blades>(target_ ^ ws.cooperative_pointpair()));
  }

 private:
  Multivector<T, Target> target_;
  double min_separation_;
  /// dP ↦ X_target ∧ dP as a matrix (eq. 18).
  Eigen::Matrix<T, rows_at_compile_time, 10> map_ =
      left_product_matrix<ProductKind::outer, masks::point_pair, blades>(target_);
};

template <class T, int N1, int N2, Mask Target>
CooperativeReachingResidual(SharedWorkspace<T, N1, N2>, const Multivector<T, Target>&)
    -> CooperativeReachingResidual<T, N1, N2, Target>;
template <class T, int N1, int N2, Mask Target>
CooperativeReachingResidual(SharedWorkspace<T, N1, N2>, const Multivector<T, Target>&, double)
    -> CooperativeReachingResidual<T, N1, N2, Target>;

#if defined(CONGA_PRECOMPILED)
CONGA_CDTS_RESIDUAL_CALL_INSTANTIATIONS(extern template, CooperativeReachingResidual)
#endif

}  // namespace conga::cdts
