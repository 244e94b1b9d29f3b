#pragma once
/// The Ceres back-end of conga::optim (component conga::ceres, links Ceres 2.1).
///
/// `solve_with_ceres(problem, q, options)` solves the same Problem as conga::optim::Solver with
/// Ceres' Levenberg–Marquardt, using our analytic Jacobians: every residual term becomes one
/// ceres::CostFunction (value and Jacobian scaled by √w, so Ceres' cost ½Σ‖·‖² equals our f), the
/// box becomes SetParameterLowerBound/UpperBound on the single parameter block q.
///
/// Ceres has no equality constraints. They are handled by an augmented-Lagrangian outer loop
/// around ceres::Solve: each constraint term becomes the residual √ρ (c(q) + y/ρ), so that Ceres
/// minimises f + yᵀc + ½ρ‖c‖² (up to a constant); after each solve y ← y + ρc if ‖c‖∞ shrank by
/// Options::feasibility_decrease since the last round, else ρ ← ρ·penalty_increase_factor. When a
/// raise no longer reduces ‖c‖∞ by Options::infeasibility_tolerance the status is `infeasible`.
/// This is the same penalty logic as our solver, one full Ceres solve per round. Ceres' cost-based
/// acceptance cannot resolve the last ~10⁻⁹ of feasibility, so when a converged round no longer
/// reduces a ‖c‖∞ already within 10⁴·constraint_tolerance, up to three minimum-norm Newton
/// corrections onto c = 0 finish it (kept only if they meet the tolerance; they move q by O(‖c‖)).
///
/// `autodiff_term<Rows, N>(functor)` turns a templated residual functor into a term whose
/// Jacobian comes from ceres::Jet, e.g. to check an analytic Jacobian or to prototype.
#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "conga/optim/options.hpp"
#include "conga/optim/problem.hpp"
#include "conga/optim/summary.hpp"

namespace conga::optim {

/// What the Ceres back-end takes besides Options.
struct CeresOptions {
  /// Linear solver of the Levenberg–Marquardt steps. DENSE_QR suits a few dense terms over
  /// n ≈ 14 variables.
  ceres::LinearSolverType linear_solver_type = ceres::DENSE_QR;
  /// Upper bound on augmented-Lagrangian rounds (ceres::Solve calls) with constraints.
  int max_outer_iterations = 30;
  /// If set, receives the ceres::Solver::Summary of the last ceres::Solve call.
  ceres::Solver::Summary* last_ceres_summary = nullptr;
};

namespace detail {

/// One of our terms as a Ceres cost: √w r(q) for a residual, √ρ (c(q) + y/ρ) for a constraint
/// (then `multipliers` points at the term's rows of y and `penalty` at ρ). Ceres evaluates
/// single-threaded here (see options()), so the scratch Jacobian is a member.
template <int N>
class TermCost final : public ceres::CostFunction {
 public:
  TermCost(const Term<N>& term, int num_variables, const double* multipliers, const double* penalty)
      : term_(term), n_(num_variables), multipliers_(multipliers), penalty_(penalty) {
    set_num_residuals(term.rows);
    mutable_parameter_block_sizes()->push_back(num_variables);
    q_.resize(num_variables);
    jacobian_.resize(term.rows, num_variables);
  }

  bool Evaluate(double const* const* parameters,
                double* residuals,
                double** jacobians) const override {
    q_ = Eigen::Map<const Vector<N>>(parameters[0], n_);
    Eigen::Map<Eigen::VectorXd> value(residuals, term_.rows);
    const bool want_jacobian = jacobians != nullptr && jacobians[0] != nullptr;
    bool ok;
    if (want_jacobian) {
      jacobian_.setZero();
      JacobianRef<N> block(jacobian_);
      ok = term_.evaluate(q_, value, &block);
    } else {
      ok = term_.evaluate(q_, value, nullptr);
    }
    if (!ok) return false;
    const double scale = penalty_ != nullptr ? std::sqrt(*penalty_) : term_.sqrt_weight;
    if (penalty_ != nullptr)
      value =
          scale * (value + Eigen::Map<const Eigen::VectorXd>(multipliers_, term_.rows) / *penalty_);
    else
      value *= scale;
    if (!value.allFinite()) return false;
    if (want_jacobian) {
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(
          jacobians[0], term_.rows, n_);
      J = scale * jacobian_;
      if (!J.allFinite()) return false;
    }
    return true;
  }

 private:
  const Term<N>& term_;
  int n_;
  const double* multipliers_;
  const double* penalty_;
  mutable Vector<N> q_;
  mutable StackedJacobian<N> jacobian_;
};

inline ceres::Solver::Options solver_options(const Options& o, const CeresOptions& c) {
  ceres::Solver::Options s;
  s.minimizer_type = ceres::TRUST_REGION;
  s.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  s.linear_solver_type = c.linear_solver_type;
  s.max_num_iterations = o.max_iterations;
  s.function_tolerance = o.function_tolerance;
  s.gradient_tolerance = o.gradient_tolerance;
  s.parameter_tolerance = o.parameter_tolerance;
  // Ceres' μ = 1/radius plays our λ; its diagonal clamps are ours.
  s.initial_trust_region_radius = 1.0 / o.initial_damping;
  s.max_trust_region_radius = 1.0 / o.min_damping;
  s.min_lm_diagonal = o.min_diagonal;
  s.max_lm_diagonal = o.max_diagonal;
  s.min_relative_decrease = o.min_relative_decrease;
  s.num_threads = 1;  // TermCost keeps scratch storage
  s.logging_type = ceres::SILENT;
  s.minimizer_progress_to_stdout = false;
  return s;
}

/// Up to three minimum-norm Newton corrections q ← Π(q − A⁺c) onto c = 0, kept only if they bring
/// ‖c‖∞ to `tolerance`. Ceres' acceptance test compares cost values, so its inner solves cannot
/// resolve the last ~10⁻⁹ of feasibility (steps whose effect on the cost is below rounding); these
/// corrections move q by O(‖c‖) and leave the cost unchanged to that order.
template <int N>
bool polish_feasibility(const Problem<N>& problem,
                        Vector<N>& q,
                        Eigen::VectorXd& c,
                        StackedJacobian<N>& A,
                        double tolerance) {
  const Vector<N> start = q;
  for (int k = 0; k < 3; ++k) {
    Eigen::MatrixXd normal = A.transpose() * A;
    normal.diagonal().array() += 1e-12 * std::max(normal.diagonal().maxCoeff(), 1e-300);
    const Vector<N> d = normal.llt().solve(A.transpose() * c);
    q = (q - d).cwiseMax(problem.lower_bounds()).cwiseMin(problem.upper_bounds());
    if (!problem.evaluate_constraints(q, c, &A) || !c.allFinite() || !A.allFinite()) break;
    if (c.template lpNorm<Eigen::Infinity>() <= tolerance) return true;
  }
  q = start;
  problem.evaluate_constraints(q, c, &A);
  return false;
}

inline Status status_of(const ceres::Solver::Summary& s) {
  switch (s.termination_type) {
    case ceres::CONVERGENCE:
    case ceres::USER_SUCCESS:
      return Status::converged;
    case ceres::NO_CONVERGENCE:
      return Status::max_iterations;
    default:
      return Status::numerical_failure;  // FAILURE: evaluation failed / USER_FAILURE
  }
}

inline std::string_view message_of(const ceres::Solver::Summary& s) {
  switch (s.termination_type) {
    case ceres::CONVERGENCE:
      return "ceres: convergence";
    case ceres::NO_CONVERGENCE:
      return "ceres: iteration limit reached";
    case ceres::USER_SUCCESS:
      return "ceres: user success";
    case ceres::USER_FAILURE:
      return "ceres: user failure";
    default:
      return "ceres: failure (Ceres' reason in Summary::detail)";
  }
}

}  // namespace detail

/// Solves `problem` from `q` (overwritten with the result) with Ceres. Options supplies the
/// tolerances, iteration limit (per ceres::Solve call), damping and penalty settings; the
/// Summary is filled as by Solver::solve (`iterations`: Ceres iterations over all rounds;
/// `cost_history`: Ceres' cost per iteration without constraints, f after each
/// augmented-Lagrangian round with them). Bad input gives Status::bad_input and leaves q as is.
template <int N>
Summary solve_with_ceres(const Problem<N>& problem,
                         Vector<N>& q,
                         const Options& options = Options{},
                         const CeresOptions& ceres_options = CeresOptions{}) {
  Summary summary;
  summary.reset();
  if (!options.is_valid()) {
    summary.message = "invalid options";
    return summary;
  }
  if (const std::string_view error = problem.check_start(q); !error.empty()) {
    summary.message = error;
    return summary;
  }
  const int n = problem.num_variables();
  const int mr = problem.num_residual_rows();
  const int mc = problem.num_constraint_rows();
  const Vector<N>& lower = problem.lower_bounds();
  const Vector<N>& upper = problem.upper_bounds();
  q = q.cwiseMax(lower).cwiseMin(upper);

  Eigen::VectorXd r(mr), c(mc);
  StackedJacobian<N> J(mr, n), A(mc, n);
  if (!problem.evaluate_residuals(q, r, &J) || !problem.evaluate_constraints(q, c, &A) ||
      !r.allFinite() || !J.allFinite() || !c.allFinite() || !A.allFinite()) {
    summary.status = Status::numerical_failure;
    summary.message = "terms not finite or not evaluable at the start point";
    return summary;
  }
  summary.initial_cost = 0.5 * r.squaredNorm();

  // Multipliers and penalty, read by the constraint costs through pointers.
  Eigen::VectorXd y = Eigen::VectorXd::Zero(mc);
  double rho = 0.0;
  if (mc > 0) {
    const double constraint_scale = A.colwise().squaredNorm().maxCoeff();
    double cost_scale = mr > 0 ? J.colwise().squaredNorm().maxCoeff() : 0.0;
    if (!(cost_scale > 0.0)) cost_scale = constraint_scale;
    rho = options.initial_penalty > 0.0 ? options.initial_penalty
          : constraint_scale > 0.0      ? 10.0 * cost_scale / constraint_scale
                                        : 1.0;
    rho = std::min(rho, options.max_penalty);
  }

  ceres::Problem ceres_problem;
  for (const Term<N>& term : problem.residual_terms())
    ceres_problem.AddResidualBlock(new detail::TermCost<N>(term, n, nullptr, nullptr), nullptr,
                                   q.data());
  Eigen::Index row = 0;
  for (const Term<N>& term : problem.constraint_terms()) {
    ceres_problem.AddResidualBlock(new detail::TermCost<N>(term, n, y.data() + row, &rho), nullptr,
                                   q.data());
    row += term.rows;
  }
  for (int i = 0; i < n; ++i) {
    if (std::isfinite(lower[i])) ceres_problem.SetParameterLowerBound(q.data(), i, lower[i]);
    if (std::isfinite(upper[i])) ceres_problem.SetParameterUpperBound(q.data(), i, upper[i]);
  }

  const ceres::Solver::Options solver_options = detail::solver_options(options, ceres_options);
  // Options::is_valid() does not know Ceres' own limits (e.g. min_trust_region_radius ≤
  // 1/initial_damping): ask Ceres first, so that its reason reaches the caller and ceres::Solve
  // does not log it through glog.
  if (std::string reason; !solver_options.IsValid(&reason)) {
    summary.message = "ceres rejected the options";
    summary.detail = "ceres: " + reason;
    return summary;
  }
  ceres::Solver::Summary ceres_summary;
  double violation = mc > 0 ? c.template lpNorm<Eigen::Infinity>() : 0.0;
  double violation_at_update = violation;
  double violation_at_raise = violation;
  bool penalty_raised = false;
  const int rounds = mc > 0 ? std::max(1, ceres_options.max_outer_iterations) : 1;
  Status status = Status::max_iterations;
  std::string_view message = "augmented-Lagrangian round limit reached";
  if (mc > 0) summary.constraint_history.push_back(violation);
  for (int round = 0; round < rounds; ++round) {
    ceres::Solve(solver_options, &ceres_problem, &ceres_summary);
    summary.iterations += ceres_summary.num_successful_steps + ceres_summary.num_unsuccessful_steps;
    summary.accepted_steps += ceres_summary.num_successful_steps;
    summary.evaluations += ceres_summary.num_jacobian_evaluations;
    status = detail::status_of(ceres_summary);
    message = detail::message_of(ceres_summary);
    if (ceres_summary.termination_type == ceres::FAILURE ||
        ceres_summary.termination_type == ceres::USER_FAILURE)
      summary.detail = "ceres: " + ceres_summary.message;
    if (mc == 0) {
      for (const ceres::IterationSummary& it : ceres_summary.iterations)
        summary.record(it.cost, false);
      break;
    }
    if (status == Status::numerical_failure) break;
    problem.evaluate_constraints(q, c, &A);
    violation = c.template lpNorm<Eigen::Infinity>();
    const bool progress = violation <= options.feasibility_decrease * violation_at_update ||
                          violation <= options.constraint_tolerance;
    // A converged round that no longer reduces an already small ‖c‖ (within 10⁴ of the
    // tolerance) has reached the resolution of Ceres' inner solves: finish with the minimum-norm
    // corrections onto c = 0. A large ‖c‖ that does not shrink calls for a larger ρ instead.
    if (!progress && status == Status::converged &&
        violation <= 1e4 * options.constraint_tolerance &&
        detail::polish_feasibility(problem, q, c, A, options.constraint_tolerance))
      violation = c.template lpNorm<Eigen::Infinity>();
    problem.evaluate_residuals(q, r, nullptr);
    summary.record(0.5 * r.squaredNorm(), true, violation);
    if (violation <= options.constraint_tolerance && status == Status::converged) break;
    if (progress) {
      y += rho * c;
      violation_at_update = violation;
      penalty_raised = false;
    } else {
      if (rho >= options.max_penalty ||
          (penalty_raised &&
           violation > (1.0 - options.infeasibility_tolerance) * violation_at_raise)) {
        status = Status::infeasible;
        message = "raising the penalty no longer reduces the violation";
        break;
      }
      rho = std::min(rho * options.penalty_increase_factor, options.max_penalty);
      penalty_raised = true;
      violation_at_raise = violation_at_update = violation;
    }
    if (round + 1 == rounds) {
      status = violation <= options.constraint_tolerance ? status : Status::max_iterations;
      if (status != Status::converged) message = "augmented-Lagrangian round limit reached";
    }
  }
  if (ceres_options.last_ceres_summary != nullptr)
    *ceres_options.last_ceres_summary = ceres_summary;

  problem.evaluate_residuals(q, r, &J);
  problem.evaluate_constraints(q, c, &A);
  summary.final_cost = 0.5 * r.squaredNorm();
  summary.constraint_violation = mc > 0 ? c.template lpNorm<Eigen::Infinity>() : 0.0;
  if (mc > 0 && status == Status::converged &&
      summary.constraint_violation > options.constraint_tolerance)
    status = Status::max_iterations;
  Vector<N> gradient = J.transpose() * r;
  if (mc > 0) gradient += A.transpose() * (y + rho * c);
  double projected = 0.0;
  for (int i = 0; i < n; ++i) {
    const double moved = std::clamp(q[i] - gradient[i], lower[i], upper[i]);
    projected = std::max(projected, std::abs(q[i] - moved));
    if ((q[i] <= lower[i] && gradient[i] > 0.0) || (q[i] >= upper[i] && gradient[i] < 0.0))
      ++summary.active_bounds;
  }
  summary.gradient_norm = projected;
  summary.penalty = rho;
  summary.damping = ceres_summary.iterations.empty()
                        ? 0.0
                        : 1.0 / ceres_summary.iterations.back().trust_region_radius;
  summary.status = status;
  summary.message = message;
  return summary;
}

/// A term whose Jacobian is computed by forward-mode automatic differentiation with
/// ceres::Jet<double, N>. `functor` is callable as `bool functor(const T* q, T* residual)` for
/// T = double and T = ceres::Jet<double, N>, writing Rows residuals (Ceres' AutoDiffCostFunction
/// convention). No heap allocation: the Jets live on the stack (N fixed).
template <int Rows, int N, class Functor>
auto autodiff_term(Functor functor) {
  static_assert(Rows > 0 && N > 0, "autodiff_term needs compile-time Rows and N");
  return [functor](const Vector<N>& q, ValueRef value, JacobianRef<N>* J_value_q) -> bool {
    if (J_value_q == nullptr) {
      std::array<double, Rows> out{};
      if (!functor(q.data(), out.data())) return false;
      for (int k = 0; k < Rows; ++k) value[k] = out[static_cast<std::size_t>(k)];
      return true;
    }
    using Jet = ceres::Jet<double, N>;
    std::array<Jet, N> q_jet;
    for (int i = 0; i < N; ++i) q_jet[static_cast<std::size_t>(i)] = Jet(q[i], i);
    std::array<Jet, Rows> out;
    if (!functor(q_jet.data(), out.data())) return false;
    for (int k = 0; k < Rows; ++k) {
      value[k] = out[static_cast<std::size_t>(k)].a;
      J_value_q->row(k) = out[static_cast<std::size_t>(k)].v.transpose();
    }
    return true;
  };
}

}  // namespace conga::optim
