#pragma once
/// Reaching a target motor (paper eq. 15): E_M = log(M̃_target M(q)) for M = M_r, M_a (or an
/// arm's own M_k).
///
/// Rows: the 6 motor-bivector coefficients {e23, e31, e12, e1∞, e2∞, e3∞} of the logarithm
/// (screw chart by default; the decoupled chart gives half the rotation angle times the axis and
/// minus half the translation). E_M = 0 exactly when M = ±M_target.
/// Jacobian: ∂E/∂q_j = J_log(M̃_target M) · (M̃_target ∂M/∂q_j), one typed product per column.
#include "conga/algebra/eigen.hpp"
#include "conga/algebra/exp_log.hpp"
#include "conga/cdts/residual.hpp"

namespace conga::cdts {

template <class T, int N1, int N2>
class MotorTargetResidual : public Residual<MotorTargetResidual<T, N1, N2>, T, N1, N2> {
  using Base = Residual<MotorTargetResidual<T, N1, N2>, T, N1, N2>;

 public:
  using Workspace = typename Base::Workspace;
  static constexpr int rows_at_compile_time = 6;
  static constexpr Mask blades = masks::motor_bivector;

  /// `motion`: which motor must reach `target`; `absolute_chart`: the chart of M_a (if used);
  /// `log_chart`: the logarithm of the residual itself.
  MotorTargetResidual(SharedWorkspace<T, N1, N2> workspace,
                      Motion motion,
                      const Motor<T>& target,
                      Chart absolute_chart = Chart::decoupled,
                      Chart log_chart = Chart::screw)
      : Base(std::move(workspace)),
        motion_(motion),
        target_reverse_(reverse(target)),
        absolute_chart_(absolute_chart),
        log_chart_(log_chart) {
    detail::check_argument(target, "MotorTargetResidual", "the target motor");
  }

  template <class R, class J>
  void evaluate(Workspace& ws, R&& r, J* J_r_q) const {
    const MotorJacobian<T, Workspace::joints_at_compile_time>* J_m_q =
        J_r_q != nullptr ? &ws.motor_jacobian(motion_, absolute_chart_) : nullptr;
    const Motor<T> E = target_reverse_ * ws.motor(motion_, absolute_chart_);
    Jacobian<T, 6, 8> J_log;
    Jacobian<T, 6, 8>* J_log_ptr = J_r_q != nullptr ? &J_log : nullptr;
    const MotorBivector<T> B =
        log_chart_ == Chart::screw ? log(E, J_log_ptr) : log_decoupled(E, J_log_ptr);
    detail::write_value(r, B);
    if (J_r_q == nullptr) return;
    // ∂E = J_log(M̃_t M) · (M̃_t ∂M): a 6×8 map composed once, then applied to ∂M/∂q.
    const Eigen::Matrix<T, 6, 8> map = to_eigen(J_log).lazyProduct(target_map_);
    *J_r_q = map.lazyProduct(*J_m_q);
  }

 private:
  Motion motion_;
  Motor<T> target_reverse_;
  Chart absolute_chart_;
  Chart log_chart_;
  /// dM ↦ M̃_target dM as a matrix.
  Eigen::Matrix<T, 8, 8> target_map_ =
      left_product_matrix<ProductKind::geometric, masks::motor, masks::motor>(target_reverse_);
};

template <class T, int N1, int N2, class... Rest>
MotorTargetResidual(SharedWorkspace<T, N1, N2>, Motion, const Motor<T>&, Rest...)
    -> MotorTargetResidual<T, N1, N2>;

#if defined(CONGA_PRECOMPILED)
CONGA_CDTS_RESIDUAL_CALL_INSTANTIATIONS(extern template, MotorTargetResidual)
#endif

}  // namespace conga::cdts
