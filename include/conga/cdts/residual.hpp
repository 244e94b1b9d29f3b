#pragma once
/// What every CDTS residual (paper section III-C) has in common: it reads the kinematics from a
/// shared DualArmWorkspace and writes its value and, on request, its Jacobian in one call.
///
/// A residual is the coefficient vector of a residual multivector E(q) (rows in the blade order of
/// E's type, listed by `blades`), and its Jacobian ∂E/∂q (rows × N, columns [q1 | q2]). Two ways to
/// evaluate one:
///
///   residual.evaluate(workspace, r, &J);   // at the workspace's current configuration
///   residual(q, r, &J);                    // sets the shared workspace to q first (the calling
///                                          // thread's copy of it:
///                                          DualArmWorkspace::for_this_thread)
///
/// The second is the term shape of conga::optim::Problem (`bool f(q, ValueRef, JacobianRef*)`),
/// so `problem.add_residual(residual.rows(), residual)` or `add_constraint` works as is. Several
/// residuals built on one workspace share its kinematics: for a solver evaluation at q, the FK,
/// Jacobians, relative/absolute motors and pointpair are computed once for all of them. Each call
/// returns false when the value or Jacobian has a non-finite entry. No heap allocation per call
/// for compile-time joint counts.
///
/// Residuals built on the cooperative pointpair P = X1 ∧ X2 (cooperative reaching, containment)
/// vanish wherever the end effectors coincide, whatever the target (section III-B): a solver
/// asked to make them zero can do so by bringing the hands together. They refuse to evaluate
/// (return false, so a solver treats the point as outside the domain) while |x1 − x2| is below
/// their `min_separation` (default kDefaultMinSeparation), so such a solve ends stalled,
/// infeasible or numerical_failure instead of `converged` at the degenerate zero.
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "conga/cdts/dual_arm.hpp"
#include "conga/cdts/jacobian_products.hpp"
#include "conga/cdts/types.hpp"
#include "conga/common/detail/scalar.hpp"

namespace conga::cdts {

template <class T, int N1, int N2>
using SharedWorkspace = std::shared_ptr<DualArmWorkspace<T, N1, N2>>;

/// A workspace for `system`, to share between the residuals of one problem.
template <class T, int N1, int N2>
[[nodiscard]] SharedWorkspace<T, N1, N2> make_workspace(const DualArm<T, N1, N2>& system) {
  return std::make_shared<DualArmWorkspace<T, N1, N2>>(system);
}

/// Default |x1 − x2| [m] below which the pointpair residuals refuse to evaluate: two end
/// effectors closer than a millimetre span no pointpair a target could be measured against.
inline constexpr double kDefaultMinSeparation = 1e-3;

namespace detail {

/// Checks a residual's min_separation argument (finite and ≥ 0; 0 turns the check off).
inline double checked_min_separation(double value, const char* who) {
  if (!(value >= 0.0) || !std::isfinite(value))
    throw std::invalid_argument(std::string("conga::cdts::") + who +
                                ": min_separation must be finite and non-negative, got " +
                                std::to_string(value));
  return value;
}

/// True when the end effectors of `ws` are at least `min_separation` apart (value part only for
/// autodiff scalars; a NaN position is left to the finiteness check of the result).
template <class Workspace>
inline bool separated(Workspace& ws, double min_separation) {
  if (min_separation == 0.0) return true;
  const auto& X1 = ws.point1();
  const auto& X2 = ws.point2();
  double squared = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double d = conga::detail::value_of(X1[i]) - conga::detail::value_of(X2[i]);
    squared += d * d;
  }
  return !(squared < min_separation * min_separation);
}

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
    const double v = conga::detail::value_of(c);
    if (!std::isfinite(v))
      throw std::invalid_argument(std::string("conga::cdts::") + who + ": " + what +
                                  " has a non-finite coefficient");
    if (v != 0.0) all_zero = false;
  }
  if (all_zero && !zero_allowed)
    throw std::invalid_argument(std::string("conga::cdts::") + who + ": " + what +
                                " is zero (the residual would vanish everywhere)");
}

}  // namespace detail

/// CRTP base: holds the shared workspace and provides the solver-facing call operator.
/// `Derived` implements `template <class R, class J> void evaluate(Workspace&, R&& r, J* J_r_q)
/// const` and `static constexpr int rows_at_compile_time`, and may implement `bool
/// evaluable(Workspace&) const` (false: the call operator fills r with NaN and returns false).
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
  bool operator()(const Eigen::MatrixBase<Q>& q, R&& r, J* J_r_q) const;

 private:
  SharedWorkspace<T, N1, N2> workspace_;
};

// Defined out of the class so that `extern template` really keeps it out of a unit that links
// conga::precompiled: g++ instantiates a member template defined in its class for inlining even
// when an explicit instantiation declaration names it.
template <class Derived, class T, int N1, int N2>
template <class Q, class R, class J>
bool Residual<Derived, T, N1, N2>::operator()(const Eigen::MatrixBase<Q>& q,
                                              R&& r,
                                              J* J_r_q) const {
  if (r.size() != rows() ||
      (J_r_q != nullptr && (J_r_q->rows() != rows() || J_r_q->cols() != workspace_->dof())))
    throw std::invalid_argument(
        "conga::cdts residual: expected a value of " + std::to_string(rows()) +
        " rows and a Jacobian of " + std::to_string(rows()) + " x " +
        std::to_string(workspace_->dof()) + ", got " + std::to_string(r.size()) +
        (J_r_q != nullptr
             ? " and " + std::to_string(J_r_q->rows()) + " x " + std::to_string(J_r_q->cols())
             : std::string()));
  // The calling thread's workspace: a const problem may be solved from several threads at
  // once, and the caches must not be shared between them (dual_arm.hpp, for_this_thread).
  Workspace& ws = workspace_->for_this_thread();
  ws.set_configuration(q);
  if (J_r_q != nullptr) ws.request_jacobians();
  const Derived& self = static_cast<const Derived&>(*this);
  if constexpr (requires { self.evaluable(ws); }) {
    if (!self.evaluable(ws)) {
      r.setConstant(T(std::numeric_limits<double>::quiet_NaN()));
      return false;
    }
  }
  using JacobianOut = std::remove_cvref_t<J>;
  constexpr bool fixed_size =
      Derived::rows_at_compile_time != Eigen::Dynamic && joints_at_compile_time != Eigen::Dynamic;
  if constexpr (fixed_size && (JacobianOut::RowsAtCompileTime == Eigen::Dynamic ||
                               JacobianOut::OuterStrideAtCompileTime == Eigen::Dynamic)) {
    // A solver's Jacobian block (optim::JacobianRef: rows and stride known at run time only)
    // gets the products of a fixed-size matrix, which Eigen unrolls and vectorises; into the
    // block itself they ran coefficient by coefficient (the Jacobian of reach_plane's residual
    // took 70 ns instead of 15).
    if (J_r_q != nullptr) {
      Eigen::Matrix<T, Derived::rows_at_compile_time, joints_at_compile_time> jacobian;
      self.evaluate(ws, r, &jacobian);
      *J_r_q = jacobian;
      return r.allFinite() && jacobian.allFinite();
    }
  }
  self.evaluate(ws, r, J_r_q);
  return r.allFinite() && detail::finite(J_r_q);
}

}  // namespace conga::cdts

/// The explicit instantiation of RESIDUAL<double, N1, N2>'s call operator (default masks) at the
/// argument types optim::Problem calls a term with: the joint vector, a value segment (an lvalue
/// Eigen::Ref) and a Jacobian block. conga::precompiled compiles it for the three rigs of
/// DualArmWorkspace (src/precompiled/residuals.cpp); the residual headers declare it `extern`
/// under CONGA_PRECOMPILED, so `problem.add_residual(reach)` compiles none of the residual.
#define CONGA_CDTS_RESIDUAL_CALL_INSTANTIATION(PREFIX, RESIDUAL, N1, N2)                         \
  PREFIX bool Residual<RESIDUAL<double, N1, N2>, double, N1, N2>::operator()<                    \
      Eigen::Matrix<double, N1 + N2, 1>, Eigen::Ref<Eigen::VectorXd>&,                           \
      Eigen::Ref<Eigen::Matrix<double, Eigen::Dynamic, N1 + N2>>>(                               \
      const Eigen::MatrixBase<Eigen::Matrix<double, N1 + N2, 1>>&, Eigen::Ref<Eigen::VectorXd>&, \
      Eigen::Ref<Eigen::Matrix<double, Eigen::Dynamic, N1 + N2>>*) const;
#define CONGA_CDTS_RESIDUAL_CALL_INSTANTIATIONS(PREFIX, RESIDUAL) \
  CONGA_CDTS_RESIDUAL_CALL_INSTANTIATION(PREFIX, RESIDUAL, 7, 7)  \
  CONGA_CDTS_RESIDUAL_CALL_INSTANTIATION(PREFIX, RESIDUAL, 6, 6)  \
  CONGA_CDTS_RESIDUAL_CALL_INSTANTIATION(PREFIX, RESIDUAL, 7, 6)
