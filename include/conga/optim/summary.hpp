#pragma once
/// What a solve did: why it stopped, how far it got, and the cost at every iteration.
#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace conga::optim {

/// Why the solver stopped.
enum class Status {
  converged,  ///< a convergence test passed and ‖c‖∞ ≤ constraint_tolerance (a KKT point)
  max_iterations,     ///< Options::max_iterations reached before any test passed
  stalled,            ///< no further decrease possible (damping at its maximum or steps refused),
                      ///< or the step or cost change vanished where the projected gradient
                      ///< did not (not a KKT point; docs/math/solvers.md §6)
  infeasible,         ///< the constraints cannot be met: ‖c‖∞ > constraint_tolerance at a
                      ///< stationary point of the constraint violation (best effort returned)
  bad_input,          ///< invalid options, start point or bounds (or no terms); nothing evaluated
  numerical_failure,  ///< a residual, constraint or Jacobian was NaN/Inf or refused to evaluate
                      ///< at the start, or at every trial point tried; the last finite iterate
                      ///< is returned
};

/// Name of a status, e.g. "converged".
[[nodiscard]] constexpr std::string_view to_string(Status status) noexcept {
  switch (status) {
    case Status::converged:
      return "converged";
    case Status::max_iterations:
      return "max_iterations";
    case Status::stalled:
      return "stalled";
    case Status::infeasible:
      return "infeasible";
    case Status::bad_input:
      return "bad_input";
    case Status::numerical_failure:
      return "numerical_failure";
  }
  return "unknown";
}

/// The outcome of Solver::solve. Reusing one Summary across solves keeps its history storage,
/// so that a warm solve allocates nothing.
struct Summary {
  /// The histories keep at most this many entries, so a max_iterations set high "to be safe"
  /// reserves no more memory than this (as IlqrSummary::kMaxHistory).
  static constexpr int kMaxHistory = 4096;

  Status status = Status::bad_input;
  /// Which test ended the solve, or what was wrong (a string literal; never owns memory).
  std::string_view message = "not solved";
  int iterations = 0;      ///< linear solves (accepted and rejected steps)
  int accepted_steps = 0;  ///< iterations whose step was taken
  int evaluations = 0;     ///< evaluations of all terms with their Jacobians
  /// f at the (box-projected) start, f = ½ Σ wᵢ‖rᵢ‖²; NaN if nothing was evaluated.
  double initial_cost = std::numeric_limits<double>::quiet_NaN();
  double final_cost = std::numeric_limits<double>::quiet_NaN();  ///< f at the returned point
  double constraint_violation = 0.0;  ///< ‖c‖∞ at the returned point (0 without constraints)
  double gradient_norm = 0.0;  ///< ‖q − Π(q − ∇ₓL)‖∞ at the returned point, L = f + yᵀc
  double penalty = 0.0;        ///< final augmented-Lagrangian penalty ρ (0 without constraints)
  double damping = 0.0;        ///< final Levenberg–Marquardt damping λ
  int active_bounds = 0;       ///< variables held at a bound in the last step
  /// When the solve did not converge: the term that dominates what is left — the constraint
  /// term with the largest ‖cₖ‖∞ if ‖c‖∞ > constraint_tolerance, else the residual term with the
  /// largest share ½wₖ‖rₖ‖² of the cost — by its name (or "constraint k" / "residual k" if it
  /// has none), and that norm or share in dominant_value. Empty after a converged solve. Owns
  /// its text (its storage is reused across solves into the same Summary).
  std::string dominant_term;
  double dominant_value = 0.0;
  /// Further detail from a back-end in its own words (Ceres' message when Ceres refused the
  /// options or failed); empty from conga's own solver. Owns its text.
  std::string detail;
  /// f after each iteration, starting with initial_cost; the first kMaxHistory entries only.
  std::vector<double> cost_history;
  /// ‖c‖∞ after each iteration, same indexing and limit (empty without constraints).
  std::vector<double> constraint_history;

  /// Back to the state before a solve, keeping the histories' storage (no deallocation).
  void reset() noexcept {
    status = Status::bad_input;
    message = "not solved";
    iterations = accepted_steps = evaluations = 0;
    initial_cost = final_cost = std::numeric_limits<double>::quiet_NaN();
    constraint_violation = gradient_norm = penalty = damping = 0.0;
    active_bounds = 0;
    dominant_term.clear();
    dominant_value = 0.0;
    detail.clear();
    cost_history.clear();
    constraint_history.clear();
  }

  /// Reserves the histories for a solve of at most `max_iterations` iterations (capped at
  /// kMaxHistory entries); with the storage of an earlier solve this allocates nothing.
  void reserve_history(int max_iterations, bool constrained) {
    const auto wanted =
        static_cast<std::size_t>(std::min(std::max(max_iterations, 0), kMaxHistory - 1) + 1);
    if (cost_history.capacity() < wanted) cost_history.reserve(wanted);
    if (constrained && constraint_history.capacity() < wanted) constraint_history.reserve(wanted);
  }

  /// Appends one iteration's cost (and ‖c‖∞ when `constrained`) while below kMaxHistory.
  void record(double cost, bool constrained, double violation = 0.0) {
    if (cost_history.size() < static_cast<std::size_t>(kMaxHistory)) cost_history.push_back(cost);
    if (constrained && constraint_history.size() < static_cast<std::size_t>(kMaxHistory))
      constraint_history.push_back(violation);
  }

  [[nodiscard]] bool success() const noexcept { return status == Status::converged; }

  /// One line, e.g. "converged (gradient) after 12 iterations (11 accepted): cost 3.1e-02 ->
  /// 1.2e-05, |c| 4.0e-12, |g| 8.1e-13, 2 bounds active".
  [[nodiscard]] std::string brief_report() const {
    char line[320];
    std::snprintf(line, sizeof line,
                  "%s (%.*s) after %d iterations (%d accepted): cost %.3e -> %.3e, |c| %.2e, "
                  "|g| %.2e, %d bounds active",
                  std::string(to_string(status)).c_str(), static_cast<int>(message.size()),
                  message.data(), iterations, accepted_steps, initial_cost, final_cost,
                  constraint_violation, gradient_norm, active_bounds);
    std::string report(line);
    if (!dominant_term.empty()) {
      char value[32];
      std::snprintf(value, sizeof value, "%.2e", dominant_value);
      report += "; dominated by '" + dominant_term + "' (" + value + ")";
    }
    return detail.empty() ? report : report + ": " + detail;
  }
};

}  // namespace conga::optim
