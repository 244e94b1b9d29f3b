#pragma once
/// What an iLQR solve did: why it stopped, how far it got, and the cost at every iteration.
#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace conga::optim {

/// Why the iLQR solver stopped.
enum class IlqrStatus {
  converged,       ///< projected gradient ≤ gradient_tolerance and constraints met (a KKT point)
  max_iterations,  ///< the iteration budget ran out first (the normal end of an MPC tick)
  stalled,         ///< no step decreases the cost any more (regularisation at its maximum)
  infeasible,      ///< the penalty reached max_penalty with constraints still violated
  bad_input,       ///< invalid options, x0, warm start or model; nothing was evaluated
  numerical_failure,  ///< a term or the dynamics refused or gave NaN/Inf along the start
                      ///< roll-out; the warm start is returned unchanged
};

[[nodiscard]] constexpr std::string_view to_string(IlqrStatus status) noexcept {
  switch (status) {
    case IlqrStatus::converged:
      return "converged";
    case IlqrStatus::max_iterations:
      return "max_iterations";
    case IlqrStatus::stalled:
      return "stalled";
    case IlqrStatus::infeasible:
      return "infeasible";
    case IlqrStatus::bad_input:
      return "bad_input";
    case IlqrStatus::numerical_failure:
      return "numerical_failure";
  }
  return "unknown";
}

/// The outcome of IlqrSolver::solve. Reused across solves it keeps its history storage, so a
/// warm MPC solve allocates nothing.
struct IlqrSummary {
  /// The histories keep at most this many entries (a huge max_iterations reserves no more).
  static constexpr int kMaxHistory = 4096;

  IlqrStatus status = IlqrStatus::bad_input;
  std::string_view message = "not solved";  ///< a string literal: which test ended the solve
  int iterations = 0;                       ///< backward passes that produced a step
  int accepted_steps = 0;
  int outer_iterations = 0;   ///< augmented-Lagrangian rounds (0 without constraints)
  int backward_failures = 0;  ///< backward passes refused (Q_uu not positive definite)
  double initial_cost = std::numeric_limits<double>::quiet_NaN();
  /// Cost of eq. 26 at the returned trajectory (without the augmented-Lagrangian terms).
  double final_cost = std::numeric_limits<double>::quiet_NaN();
  /// Projected ∞-norm of ∂J/∂u at the last linearisation: the returned trajectory, except when
  /// the iteration budget ends the solve (then the one before the last step; MPC ticks skip the
  /// extra linearisation).
  double gradient_norm = std::numeric_limits<double>::quiet_NaN();
  double constraint_violation = 0.0;  ///< worst equality |c| or limit excess (∞-norm)
  double expected_decrease = 0.0;     ///< predicted by the last backward pass, full step
  double last_step = 0.0;             ///< α of the last accepted step
  double regularization = 0.0;        ///< final μ
  double penalty = 0.0;               ///< final ρ (0 without constraints)
  int active_control_limits = 0;      ///< control entries at a limit in the returned solution
  /// Total cost (with augmented-Lagrangian terms while they are active) after each iteration,
  /// starting with the start roll-out's; at most kMaxHistory entries.
  std::vector<double> cost_history;

  void reset() noexcept {
    status = IlqrStatus::bad_input;
    message = "not solved";
    iterations = accepted_steps = outer_iterations = backward_failures = 0;
    initial_cost = final_cost = gradient_norm = std::numeric_limits<double>::quiet_NaN();
    constraint_violation = expected_decrease = last_step = regularization = penalty = 0.0;
    active_control_limits = 0;
    cost_history.clear();
  }

  void reserve(int max_iterations) {
    const auto wanted = static_cast<std::size_t>(std::min(max_iterations, kMaxHistory - 1) + 1);
    if (cost_history.capacity() < wanted) cost_history.reserve(wanted);
  }

  void record(double cost) {
    if (cost_history.size() < cost_history.capacity()) cost_history.push_back(cost);
  }

  [[nodiscard]] bool success() const noexcept { return status == IlqrStatus::converged; }

  /// One line, e.g. "converged (gradient) after 4 iterations (4 accepted): cost 1.2e+00 ->
  /// 3.4e-03, |g| 2.1e-09, |c| 0.0e+00, mu 1.0e-09, 3 limits active".
  [[nodiscard]] std::string brief_report() const {
    char line[320];
    std::snprintf(line, sizeof line,
                  "%s (%.*s) after %d iterations (%d accepted): cost %.3e -> %.3e, |g| %.2e, "
                  "|c| %.2e, mu %.1e, %d limits active",
                  std::string(to_string(status)).c_str(), static_cast<int>(message.size()),
                  message.data(), iterations, accepted_steps, initial_cost, final_cost,
                  gradient_norm, constraint_violation, regularization, active_control_limits);
    return line;
  }
};

}  // namespace conga::optim
