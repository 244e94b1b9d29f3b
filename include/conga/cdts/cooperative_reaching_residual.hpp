#pragma once
/// Cooperative reaching (paper eq. 17–18, experiment A): E = X_target ∧ P with P = X1 ∧ X2 the
/// cooperative pointpair, J = X_target ∧ J_p_q.
///
/// For a point target, X_t ∧ X1 ∧ X2 is the circle through the three points; it vanishes exactly
/// when the target coincides with one of the two end effectors — whichever is closer is free to go
/// there — and also, whatever the target, when the end effectors coincide (P = 0, section III-B:
/// keep them apart, e.g. with an EndEffectorDistanceResidual or the pattern of eq. 23). Rows: the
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

  CooperativeReachingResidual(SharedWorkspace<T, N1, N2> workspace,
                              const Multivector<T, Target>& target)
      : Base(std::move(workspace)), target_(target) {
    residual_detail::check_argument(target, "CooperativeReachingResidual", "the target");
  }

  template <class R, class J>
  void evaluate(Workspace& ws, R&& r, J* J_r_q) const {
    if (J_r_q != nullptr) *J_r_q = map_.lazyProduct(ws.cooperative_pointpair_jacobian());
    residual_detail::write_value(r, Multivector<T, blades>(target_ ^ ws.cooperative_pointpair()));
  }

 private:
  Multivector<T, Target> target_;
  /// dP ↦ X_target ∧ dP as a matrix (eq. 18).
  Eigen::Matrix<T, rows_at_compile_time, 10> map_ =
      left_product_matrix<ProductKind::outer, masks::point_pair, blades>(target_);
};

template <class T, int N1, int N2, Mask Target>
CooperativeReachingResidual(SharedWorkspace<T, N1, N2>, const Multivector<T, Target>&)
    -> CooperativeReachingResidual<T, N1, N2, Target>;

}  // namespace conga::cdts
