#pragma once
/// End-effector distance (paper eq. 21): E_d = −2 X1·X2 − d² = |x1 − x2|² − d², one row, in m².
/// Jacobian: [−2 (∂X1)·X2 | −2 X1·(∂X2)], one inner product per column.
#include "conga/cdts/residual.hpp"

namespace conga::cdts {

template <class T, int N1, int N2>
class EndEffectorDistanceResidual
    : public Residual<EndEffectorDistanceResidual<T, N1, N2>, T, N1, N2> {
  using Base = Residual<EndEffectorDistanceResidual<T, N1, N2>, T, N1, N2>;

 public:
  using Workspace = typename Base::Workspace;
  static constexpr Mask blades = masks::scalar;
  static constexpr int rows_at_compile_time = 1;

  /// `distance` = d [m] (any sign; only d² enters).
  EndEffectorDistanceResidual(SharedWorkspace<T, N1, N2> workspace, const T& distance)
      : Base(std::move(workspace)), distance_squared_(distance * distance) {
    if (!std::isfinite(conga::detail::value_of(distance)))
      throw std::invalid_argument(
          "conga::cdts::EndEffectorDistanceResidual: the distance is not finite");
  }

  template <class R, class J>
  void evaluate(Workspace& ws, R&& r, J* J_r_q) const {
    const Point<T>& X1 = ws.point1();
    const Point<T>& X2 = ws.point2();
    if (J_r_q != nullptr) {
      const auto& J1 = ws.point1_jacobian();
      const auto& J2 = ws.point2_jacobian();
      const Eigen::Index n1 = J1.cols(), n2 = J2.cols();
      for (Eigen::Index j = 0; j < n1; ++j)
        (*J_r_q)(0, j) = T(-2) * scalar_product(detail::read_column<T, masks::point>(J1, j), X2);
      for (Eigen::Index j = 0; j < n2; ++j)
        (*J_r_q)(0, n1 + j) =
            T(-2) * scalar_product(X1, detail::read_column<T, masks::point>(J2, j));
    }
    r[0] = T(-2) * scalar_product(ws.point1(), ws.point2()) - distance_squared_;
  }

 private:
  T distance_squared_;
};

template <class T, int N1, int N2>
EndEffectorDistanceResidual(SharedWorkspace<T, N1, N2>, const T&)
    -> EndEffectorDistanceResidual<T, N1, N2>;

#if defined(CONGA_PRECOMPILED)
CONGA_CDTS_RESIDUAL_CALL_INSTANTIATIONS(extern template, EndEffectorDistanceResidual)
#endif

}  // namespace conga::cdts
