#pragma once
/// Cooperative containment (paper eq. 19–20, experiment B and Fig. 2): E = X_d × P, the
/// commutator ½(X_d P − P X_d) of a primitive with the cooperative pointpair, J = X_d × J_p_q.
///
/// P = X1 ∧ X2 generates the conformal flow that fixes X1 and X2 and moves every other point
/// along the circles through both; X_d × P is the rate at which that flow changes X_d, so it is
/// zero exactly when X_d is carried into itself, i.e. when X_d passes through both end effectors
/// (and trivially when P = 0, the coincident case of section III-B, which the residual refuses
/// closer than min_separation: residual.hpp). X_d in OPNS form: a Circle
/// (rows: the 10 grade-3 blades), a Sphere or a Plane (grade 4, 5 resp. fewer rows), a Line
/// (grade 3). The rows are the blades of `blades` in blade order.
#include "conga/cdts/residual.hpp"

namespace conga::cdts {

template <class T, int N1, int N2, Mask Primitive>
class ContainmentResidual : public Residual<ContainmentResidual<T, N1, N2, Primitive>, T, N1, N2> {
  using Base = Residual<ContainmentResidual<T, N1, N2, Primitive>, T, N1, N2>;

 public:
  using Workspace = typename Base::Workspace;
  static constexpr Mask blades =
      product_mask_v<ProductKind::commutator, Primitive, masks::point_pair>;
  static constexpr int rows_at_compile_time = mask_size(blades);
  static_assert(rows_at_compile_time > 0, "X_d × P is identically zero for this type");

  /// `min_separation` [m]: below this |x1 − x2| the residual refuses to evaluate (the
  /// coincident zero, see residual.hpp); 0 turns the check off.
  ContainmentResidual(SharedWorkspace<T, N1, N2> workspace,
                      const Multivector<T, Primitive>& primitive,
                      double min_separation = kDefaultMinSeparation)
      : Base(std::move(workspace)),
        primitive_(primitive),
        min_separation_(detail::checked_min_separation(min_separation, "ContainmentResidual")) {
    detail::check_argument(primitive, "ContainmentResidual", "the primitive X_d");
  }

  [[nodiscard]] double min_separation() const noexcept { return min_separation_; }
  /// False while the end effectors are closer than min_separation().
  bool evaluable(Workspace& ws) const { return detail::separated(ws, min_separation_); }

  template <class R, class J>
  void evaluate(Workspace& ws, R&& r, J* J_r_q) const {
    if (J_r_q != nullptr)
      detail::multiply_columns<false>(map_, ws.cooperative_pointpair_jacobian(), *J_r_q);
    detail::write_value(r,
                        Multivector<T, blades>(commutator(primitive_, ws.cooperative_pointpair())));
  }

 private:
  Multivector<T, Primitive> primitive_;
  double min_separation_;
  /// dP ↦ X_d × dP as a matrix (eq. 20), fixed for the residual's lifetime.
  Eigen::Matrix<T, rows_at_compile_time, 10> map_ =
      left_product_matrix<ProductKind::commutator, masks::point_pair, blades>(primitive_);
};

template <class T, int N1, int N2, Mask Primitive>
ContainmentResidual(SharedWorkspace<T, N1, N2>, const Multivector<T, Primitive>&)
    -> ContainmentResidual<T, N1, N2, Primitive>;
template <class T, int N1, int N2, Mask Primitive>
ContainmentResidual(SharedWorkspace<T, N1, N2>, const Multivector<T, Primitive>&, double)
    -> ContainmentResidual<T, N1, N2, Primitive>;

}  // namespace conga::cdts
