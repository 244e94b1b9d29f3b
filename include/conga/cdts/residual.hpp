#pragma once
/// What every CDTS residual (paper section III-C) has in common: it reads the kinematics from a
/// shared DualArmWorkspace and writes its value and, on request, its Jacobian in one call.
///
/// A residual is the coefficient vector of a residual multivector E(q) (rows in the blade order of
/// E's type, listed by `blades`), and its Jacobian ∂E/∂q (rows × N, columns [q1 | q2]). Two ways to
/// evaluate one:
///
///   residual.evaluate(workspace, r, &J);   // at the workspace's current configuration
///   residual(q, r, &J);                    // sets the shared workspace to q first
///
/// The second is the term shape of conga::optim::Problem (`bool f(q, ValueRef, JacobianRef*)`),
/// so `problem.add_residual(residual.rows(), residual)` or `add_constraint` works as is. Several
/// residuals built on one workspace share its kinematics: for a solver evaluation at q, the FK,
/// Jacobians, relative/absolute motors and pointpair are computed once for all of them. Each call
/// returns false when the value or Jacobian has a non-finite entry. No heap allocation per call
/// for compile-time joint counts.
#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "conga/cdts/dual_arm.hpp"
#include "conga/cdts/jacobian_products.hpp"
#include "conga/cdts/types.hpp"
#include "conga/kinematics/scalar.hpp"

namespace conga::cdts {

template <class T, int N1, int N2>
using SharedWorkspace = std::shared_ptr<DualArmWorkspace<T, N1, N2>>;

/// A workspace for `system`, to share between the residuals of one problem.
template <class T, int N1, int N2>
[[nodiscard]] SharedWorkspace<T, N1, N2> make_workspace(const DualArm<T, N1, N2>& system) {
  return std::make_shared<DualArmWorkspace<T, N1, N2>>(system);
}

namespace residual_detail {

template <class R, class MV>
inline void write_value(R& r, const MV& x) {
  eigen_assert(r.size() == MV::size);
  for (int i = 0; i < MV::size; ++i) r[i] = x.c[static_cast<std::size_t>(i)];
}

template <class J>
inline bool finite(const J* jacobian) {
  return jacobian == nullptr || jacobian->allFinite();
}

/// Throws std::invalid_argument naming `who` and `what` when x has a non-finite coefficient or,
/// unless `zero_allowed`, is zero (a zero target primitive makes a residual identically zero).
template <class T, Mask M>
inline void check_argument(const Multivector<T, M>& x,
                           const char* who,
                           const char* what,
                           bool zero_allowed = false) {
  bool all_zero = true;
  for (const T& c : x.c) {
    const double v = kinematics_detail::value_of(c);
    if (!std::isfinite(v))
      throw std::invalid_argument(std::string("conga::cdts::") + who + ": " + what +
                                  " has a non-finite coefficient");
    if (v != 0.0) all_zero = false;
  }
  if (all_zero && !zero_allowed)
    throw std::invalid_argument(std::string("conga::cdts::") + who + ": " + what +
                                " is zero (the residual would vanish everywhere)");
}

}  // namespace residual_detail

/// CRTP base: holds the shared workspace and provides the solver-facing call operator.
/// `Derived` implements `template <class R, class J> void evaluate(Workspace&, R&& r, J* J_r_q)
/// const` and `static constexpr int rows_at_compile_time`.
template <class Derived, class T, int N1, int N2>
class Residual {
 public:
  using Scalar = T;
  using Workspace = DualArmWorkspace<T, N1, N2>;
  static constexpr int joints_at_compile_time = Workspace::joints_at_compile_time;

  explicit Residual(SharedWorkspace<T, N1, N2> workspace) : workspace_(std::move(workspace)) {
    if (!workspace_)
      throw std::invalid_argument("conga::cdts residual: the workspace pointer is null");
  }

  [[nodiscard]] static constexpr int rows() noexcept { return Derived::rows_at_compile_time; }
  [[nodiscard]] const SharedWorkspace<T, N1, N2>& workspace() const noexcept { return workspace_; }

  /// Value (and Jacobian if J_r_q is not null) at q = [q1; q2]. `r` must have rows() entries and
  /// *J_r_q be rows() × dof(), else std::invalid_argument before anything is written (a
  /// programming error, docs/conventions.md §4). Returns false if any entry is not finite.
  template <class Q, class R, class J>
  bool operator()(const Eigen::MatrixBase<Q>& q, R&& r, J* J_r_q) const {
    if (r.size() != rows() ||
        (J_r_q != nullptr && (J_r_q->rows() != rows() || J_r_q->cols() != workspace_->dof())))
      throw std::invalid_argument(
          "conga::cdts residual: expected a value of " + std::to_string(rows()) +
          " rows and a Jacobian of " + std::to_string(rows()) + " x " +
          std::to_string(workspace_->dof()) + ", got " + std::to_string(r.size()) +
          (J_r_q != nullptr
               ? " and " + std::to_string(J_r_q->rows()) + " x " + std::to_string(J_r_q->cols())
               : std::string()));
    workspace_->set_configuration(q);
    static_cast<const Derived&>(*this).evaluate(*workspace_, r, J_r_q);
    return r.allFinite() && residual_detail::finite(J_r_q);
  }

 private:
  SharedWorkspace<T, N1, N2> workspace_;
};

}  // namespace conga::cdts
