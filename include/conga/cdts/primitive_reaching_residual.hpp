#pragma once
/// Reaching a primitive with a moved primitive (paper eq. 16): E = X_d ∧ (M X M̃) for
/// M = M_r, M_a (or an arm's M_k — e.g. Π ∧ X_k, the "individual" reaching of Fig. 2).
///
/// With X a point (e0 for the frame origin) and X_d a line, circle, plane or sphere in OPNS form,
/// E = 0 exactly when the moved point lies on X_d. Rows: the blades of X_d ∧ Y (`blades`), e.g.
/// 1 row (e1230∞) for a plane or a sphere and a point, 5 rows (grade 4) for a circle or a line and
/// a point. Jacobian: X_d ∧ ∂Y/∂q_j with ∂Y = 2⟨∂M X M̃⟩ (one product each, fused per column).
#include "conga/cdts/residual.hpp"

namespace conga::cdts {

template <class T, int N1, int N2, Mask Target, Mask Moved = masks::point>
class PrimitiveReachingResidual
    : public Residual<PrimitiveReachingResidual<T, N1, N2, Target, Moved>, T, N1, N2> {
  using Base = Residual<PrimitiveReachingResidual<T, N1, N2, Target, Moved>, T, N1, N2>;
  using Differential = SandwichDifferential<T, masks::motor, Moved>;

 public:
  using Workspace = typename Base::Workspace;
  static constexpr Mask blades =
      product_mask_v<ProductKind::outer, Target, Differential::result_mask>;
  static constexpr int rows_at_compile_time = mask_size(blades);
  static_assert(rows_at_compile_time > 0, "X_d ∧ (M X M̃) is identically zero for these types");

  /// `target` = X_d (world frame for Motion::arm1/arm2/absolute; frame 2 for Motion::relative),
  /// `moved` = X in the moving frame (default: its origin e0).
  PrimitiveReachingResidual(SharedWorkspace<T, N1, N2> workspace,
                            Motion motion,
                            const Multivector<T, Target>& target,
                            const Multivector<T, Moved>& moved,
                            Chart absolute_chart = Chart::decoupled)
      : Base(std::move(workspace)),
        motion_(motion),
        target_(target),
        moved_(moved),
        absolute_chart_(absolute_chart) {
    detail::check_argument(target, "PrimitiveReachingResidual", "the target X_d");
    detail::check_argument(moved, "PrimitiveReachingResidual", "the moved primitive X");
  }

  static constexpr bool kMovedMayBeOrigin = Moved == masks::point || Moved == bit(blade::e0);

  /// X = e0, the origin of the moving frame (the end effector's TCP for Motion::arm1/arm2): the
  /// common case, so the moved point may be left out. Class template argument deduction then
  /// picks Moved = the mask of `origin<T>()` (e0 alone, the cheapest), as writing origin<T>()
  /// out does; an explicit Moved = masks::point works too.
  PrimitiveReachingResidual(SharedWorkspace<T, N1, N2> workspace,
                            Motion motion,
                            const Multivector<T, Target>& target,
                            Chart absolute_chart = Chart::decoupled) requires kMovedMayBeOrigin
      : PrimitiveReachingResidual(
            std::move(workspace), motion, target, origin<T>(), absolute_chart) {}

  template <class R, class J>
  void evaluate(Workspace& ws, R&& r, J* J_r_q) const {
    if (J_r_q != nullptr) {
      const auto& J_m_q = ws.motor_jacobian(motion_, absolute_chart_);
      const Eigen::Matrix<T, rows_at_compile_time, 8> map =
          target_map_.lazyProduct(sandwich_matrix(ws.motor(motion_, absolute_chart_), moved_));
      *J_r_q = map.lazyProduct(J_m_q);
    }
    const Multivector<T, blades> E = target_ ^ apply(ws.motor(motion_, absolute_chart_), moved_);
    detail::write_value(r, E);
  }

 private:
  Motion motion_;
  Multivector<T, Target> target_;
  Multivector<T, Moved> moved_;
  Chart absolute_chart_;
  /// dY ↦ X_d ∧ dY as a matrix.
  Eigen::Matrix<T, rows_at_compile_time, mask_size(Differential::result_mask)> target_map_ =
      left_product_matrix<ProductKind::outer, Differential::result_mask, blades>(target_);
};

template <class T, int N1, int N2, Mask Target, Mask Moved, class... Rest>
PrimitiveReachingResidual(SharedWorkspace<T, N1, N2>,
                          Motion,
                          const Multivector<T, Target>&,
                          const Multivector<T, Moved>&,
                          Rest...) -> PrimitiveReachingResidual<T, N1, N2, Target, Moved>;
template <class T, int N1, int N2, Mask Target>
PrimitiveReachingResidual(SharedWorkspace<T, N1, N2>, Motion, const Multivector<T, Target>&)
    -> PrimitiveReachingResidual<T, N1, N2, Target, bit(blade::e0)>;
template <class T, int N1, int N2, Mask Target>
PrimitiveReachingResidual(SharedWorkspace<T, N1, N2>, Motion, const Multivector<T, Target>&, Chart)
    -> PrimitiveReachingResidual<T, N1, N2, Target, bit(blade::e0)>;

}  // namespace conga::cdts
